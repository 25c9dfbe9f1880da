// Saving the obstacle map (map_server's PGM + YAML): a save that cannot complete (a full disk,
// a missing or non-directory parent) reports an error naming the file and why, and leaves the
// map saved before byte for byte, with no temporary file beside it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "scratch_files.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_map_files.hpp"

#include <octomap/OcTree.h>

namespace wheelchair_nav {
namespace {

using namespace testing_files;

Grid2D smallGrid(int8_t fill) { return Grid2D(10, 8, 0.05, Eigen::Vector2d(-1.0, 2.0), fill); }

class GridMapFiles : public ScratchDirTest {};

TEST_F(GridMapFiles, WritesMapServerFormat) {
  Grid2D g = smallGrid(Grid2D::kFree);
  g.at({0, 0}) = Grid2D::kOccupied;
  g.at({1, 0}) = Grid2D::kUnknown;
  EXPECT_EQ(errorOf([&] { saveMapServerFiles(g, path("map")); }), "");
  const std::string pgm = readBytes(path("map.pgm"));
  const std::string header = "P5\n# wheelchair_nav obstacle map\n10 8\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 80u);
  EXPECT_EQ(pgm.compare(0, header.size(), header), 0);
  // The last image row is the grid's row 0: occupied, unknown, then free.
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 70]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 71]), 205);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 72]), 254);
  const std::string yaml = readBytes(path("map.yaml"));
  EXPECT_EQ(yaml.rfind("image: map.pgm\nresolution: 0.05\norigin: [-1, 2, 0.0]\n", 0), 0u) << yaml;
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.pgm", "map.yaml"}));
}

// The disk fills up while the map is saved: the small files fit in the stream's buffer, so
// today's check before close saw no error and reported success over truncated files.
TEST_F(GridMapFiles, FullDiskReportsAnErrorAndKeepsTheOldMap) {
  saveMapServerFiles(smallGrid(Grid2D::kFree), path("map"));
  const std::string old_pgm = readBytes(path("map.pgm")), old_yaml = readBytes(path("map.yaml"));
  ASSERT_FALSE(old_pgm.empty());
  std::string error;
  {
    FileSizeLimit full(40);  // smaller than either file: every write past 40 bytes fails (EFBIG)
    ASSERT_TRUE(full.ok());
    error = errorOf([&] { saveMapServerFiles(smallGrid(Grid2D::kOccupied), path("map")); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "no error (or not why): '" << error << "'";
  EXPECT_NE(error.find(path("map")), std::string::npos) << error;
  EXPECT_TRUE(holdsBytes(path("map.pgm"), old_pgm));
  EXPECT_TRUE(holdsBytes(path("map.yaml"), old_yaml));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.pgm", "map.yaml"}));
}

// A big map fills the disk part way through the image: the old map must survive.
TEST_F(GridMapFiles, DiskFullingMidImageKeepsTheOldMap) {
  saveMapServerFiles(smallGrid(Grid2D::kFree), path("map"));
  const std::string old_pgm = readBytes(path("map.pgm")), old_yaml = readBytes(path("map.yaml"));
  const Grid2D big(1000, 1000, 0.05, Eigen::Vector2d::Zero(), Grid2D::kFree);
  std::string error;
  {
    FileSizeLimit full(256 * 1024);
    ASSERT_TRUE(full.ok());
    error = errorOf([&] { saveMapServerFiles(big, path("map")); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "no error (or not why): '" << error << "'";
  EXPECT_TRUE(holdsBytes(path("map.pgm"), old_pgm));
  EXPECT_TRUE(holdsBytes(path("map.yaml"), old_yaml));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.pgm", "map.yaml"}));
}

TEST_F(GridMapFiles, UnwritablePrefixesAreRefusedWithTheReason) {
  writeBytes(path("plain_file"), "not a directory");
  const std::string not_dir = errorOf([&] { saveMapServerFiles(smallGrid(Grid2D::kFree), path("plain_file/map")); });
  EXPECT_NE(not_dir.find("Not a directory"), std::string::npos) << "'" << not_dir << "'";
  const std::string missing = errorOf([&] { saveMapServerFiles(smallGrid(Grid2D::kFree), path("missing/map")); });
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << "'" << missing << "'";
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"plain_file"}));
  EXPECT_EQ(readBytes(path("plain_file")), "not a directory");
}

octomap::OcTree smallTree(float occupied_x) {
  octomap::OcTree tree(0.05);
  tree.updateNode(octomap::point3d(occupied_x, 0.0f, 0.5f), true);
  tree.updateNode(octomap::point3d(0.0f, 1.0f, 0.5f), false);
  return tree;
}

// ~save_map's three files: written together, loadable; refused prefixes write nothing.
TEST_F(GridMapFiles, ObstacleMapSavesAllThreeFiles) {
  const std::string written = saveObstacleMapFiles(smallTree(1.0f), smallGrid(Grid2D::kFree), path("map"));
  EXPECT_NE(written.find(path("map") + ".bt"), std::string::npos) << written;
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.bt", "map.pgm", "map.yaml"}));
  octomap::OcTree loaded(0.05);
  ASSERT_TRUE(loaded.readBinary(path("map.bt")));
  const octomap::OcTreeNode* node = loaded.search(octomap::point3d(1.0f, 0.0f, 0.5f));
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(loaded.isNodeOccupied(node));
}

TEST_F(GridMapFiles, ObstacleMapFullDiskKeepsAllThreeOldFiles) {
  saveObstacleMapFiles(smallTree(1.0f), smallGrid(Grid2D::kFree), path("map"));
  const std::string old_bt = readBytes(path("map.bt")), old_yaml = readBytes(path("map.yaml")),
                    old_pgm = readBytes(path("map.pgm"));
  const Grid2D big(1000, 1000, 0.05, Eigen::Vector2d::Zero(), Grid2D::kFree);  // the .pgm does not fit
  std::string error;
  {
    FileSizeLimit full(256 * 1024);
    ASSERT_TRUE(full.ok());
    error = errorOf([&] { saveObstacleMapFiles(smallTree(2.0f), big, path("map")); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_NE(error.find(path("map.pgm")), std::string::npos) << error;
  EXPECT_TRUE(holdsBytes(path("map.bt"), old_bt));
  EXPECT_TRUE(holdsBytes(path("map.yaml"), old_yaml));
  EXPECT_TRUE(holdsBytes(path("map.pgm"), old_pgm));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.bt", "map.pgm", "map.yaml"}));
}

TEST_F(GridMapFiles, BadPrefixesAreRefusedWithAReason) {
  writeBytes(path("plain_file"), "x");
  fs::create_directory(path("maps"));
  const auto refused = [&](const std::string& prefix) {
    return errorOf([&] { saveObstacleMapFiles(smallTree(1.0f), smallGrid(Grid2D::kFree), prefix); });
  };
  EXPECT_NE(refused("").find("empty"), std::string::npos) << refused("");
  EXPECT_NE(refused(path("maps")).find("is a directory"), std::string::npos) << refused(path("maps"));
  EXPECT_NE(refused(path("maps/")).find("directory"), std::string::npos) << refused(path("maps/"));
  EXPECT_NE(refused(path("missing/map")).find("No such file or directory"), std::string::npos);
  EXPECT_NE(refused(path("plain_file/map")).find("Not a directory"), std::string::npos);
  const std::string nul = refused(path("map") + std::string(1, '\0') + "x");
  EXPECT_NE(nul.find("NUL"), std::string::npos) << nul;
  EXPECT_NE(nul.find("map\\x00x"), std::string::npos) << "the prefix is not shown: " << nul;
  EXPECT_NE(refused(path("map\tx")).find("control character"), std::string::npos);
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"maps", "plain_file"}));
  EXPECT_TRUE(fs::is_empty(path("maps")));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
