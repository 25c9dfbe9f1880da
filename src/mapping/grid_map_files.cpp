#include "wheelchair_nav/mapping/grid_map_files.hpp"

#include <octomap/OcTree.h>

#include <sstream>
#include <vector>

namespace wheelchair_nav {

namespace {

std::string pgmImage(const Grid2D& grid) {
  std::string pgm = "P5\n# wheelchair_nav obstacle map\n" + std::to_string(grid.width) + " " +
                    std::to_string(grid.height) + "\n255\n";
  pgm.reserve(pgm.size() + grid.size());
  for (int y = grid.height - 1; y >= 0; --y) {  // image rows run top-down, grid rows bottom-up
    for (int x = 0; x < grid.width; ++x) {
      const int8_t v = grid.at({x, y});
      pgm += static_cast<char>(v < 0 ? 205 : (v >= 50 ? 0 : 254));
    }
  }
  return pgm;
}

std::string mapServerYaml(const Grid2D& grid, const std::string& prefix) {
  std::ostringstream yaml;
  yaml << "image: " << prefix.substr(prefix.find_last_of('/') + 1) << ".pgm\nresolution: " << grid.resolution
       << "\norigin: [" << grid.origin.x() << ", " << grid.origin.y()
       << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  return yaml.str();
}

std::vector<FileContent> mapServerFiles(const Grid2D& grid, const std::string& prefix) {
  return {{prefix + ".yaml", mapServerYaml(grid, prefix)}, {prefix + ".pgm", pgmImage(grid)}};
}

void checkPrefix(const std::string& prefix) {
  if (const std::string problem = savePathProblem(prefix); !problem.empty())
    throw FileSaveError(prefix, "refused as the map's prefix: " + problem);
}

}  // namespace

void saveMapServerFiles(const Grid2D& grid, const std::string& prefix) {
  checkPrefix(prefix);
  writeFilesAtomically(mapServerFiles(grid, prefix));
}

std::string saveObstacleMapFiles(const octomap::OcTree& tree, const Grid2D& grid, const std::string& prefix) {
  checkPrefix(prefix);
  std::ostringstream bt;
  if (!tree.writeBinaryConst(bt)) throw FileSaveError(prefix + ".bt", "the OctoMap did not serialise");
  std::vector<FileContent> files = mapServerFiles(grid, prefix);
  files.insert(files.begin(), FileContent{prefix + ".bt", bt.str()});
  writeFilesAtomically(files);
  return prefix + ".bt, " + prefix + ".yaml and " + prefix + ".pgm";
}

}  // namespace wheelchair_nav
