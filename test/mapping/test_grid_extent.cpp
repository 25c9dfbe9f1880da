// A map that grows (issue 13): the grid extent follows the mapped area in chunks or rolls with
// the chair, within a memory cap; re-made grids keep their cells at the same world position
// and equal a fresh projection; the planner's grid grows to reach an off-map goal; a saved
// OctoMap loads back.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/mapping/grid_extent.hpp"
#include "wheelchair_nav/mapping/grid_reframe.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"

using namespace wheelchair_nav;

namespace {

GridExtentConfig extentConfig(GridMode mode = GridMode::kBounds) {
  GridExtentConfig config;
  config.mode = mode;
  config.resolution = 0.05;
  config.chunk = 2.0;
  config.rolling_window_size = 8.0;
  config.max_cells = 4000000;
  return config;
}

Eigen::AlignedBox2d box(double x0, double y0, double x1, double y1) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}

bool onChunks(double v, double chunk) { return std::abs(v / chunk - std::round(v / chunk)) < 1e-9; }

/// What a Kinect 0.8 m up at (x, 0) looking along +x sees in a 2.4 m wide corridor: the two
/// walls (y = +-1.2) and the floor from 0.5 to 3 m ahead, and the posts standing every 2 m
/// at (2 k + 0.02, 0.62) within that range.
std::vector<Eigen::Vector3f> corridorView(float x) {
  std::vector<Eigen::Vector3f> points;
  for (float d = 0.5f; d <= 3.0f; d += 0.04f) {
    for (float z = 0.0f; z <= 1.2f; z += 0.05f) points.emplace_back(x + d, 1.2f, z), points.emplace_back(x + d, -1.2f, z);
    for (float y = -1.15f; y < 1.15f; y += 0.05f) points.emplace_back(x + d, y, 0.0f);
  }
  for (float post = 2.0f * std::ceil((x + 0.5f) / 2.0f); post <= x + 3.0f; post += 2.0f)
    for (float z = 0.0f; z <= 1.0f; z += 0.05f) points.emplace_back(post + 0.02f, 0.62f, z);
  return points;
}

ObstacleMapperConfig mapperConfig() {
  ObstacleMapperConfig config;
  config.resolution = 0.05;
  config.max_range = 3.5;
  return config;
}

GridProjectionConfig projectionConfig() {
  GridProjectionConfig config;
  config.resolution = 0.05;
  config.inflation_radius = 0.3;
  return config;
}

Eigen::AlignedBox2d extentOf(const Grid2D& grid) { return Eigen::AlignedBox2d(grid.origin, grid.maxCorner()); }

Eigen::AlignedBox2d xyOf(const Eigen::AlignedBox3f& b) {
  return Eigen::AlignedBox2d(b.min().head<2>().cast<double>(), b.max().head<2>().cast<double>());
}

/// Drives a mapper down the corridor from x = 0 to `to` in 0.25 m steps, the grid following
/// `policy` as the nodelet's does; returns how often the grid was re-made.
int driveCorridor(ObstacleMapper& mapper, const OctomapGridProjector& projector, const GridExtentPolicy& policy,
                  ProjectedGrids& grids, float to) {
  int reframes = 0;
  for (float x = 0.0f; x <= to; x += 0.25f) {
    const Eigen::Vector3f sensor(x, 0.0f, 0.8f);
    mapper.insertCloud(corridorView(x), sensor);
    const Eigen::AlignedBox2d changed = xyOf(mapper.lastUpdateBounds());
    const Eigen::AlignedBox2d current = extentOf(grids.occupancy);
    const Eigen::AlignedBox2d next = policy.next(current, changed, sensor.head<2>().cast<double>());
    if (!next.isApprox(current)) {
      projector.reframe(mapper.tree(), grids, next);
      ++reframes;
    }
    projector.update(mapper.tree(), grids, changed.min(), changed.max());
  }
  return reframes;
}

}  // namespace

TEST(GridExtentPolicy, BoundsGrowInChunksToCoverNewKnownSpace) {
  const GridExtentPolicy policy(extentConfig());
  const Eigen::AlignedBox2d start = box(-6, -6, 6, 6);
  // Inside: the extent stays (the same box, so the grid is not re-made).
  EXPECT_TRUE(policy.next(start, box(1, -1, 5, 1), Eigen::Vector2d(1, 0)).isApprox(start));
  // Known space beyond +x: the grid grows there by at least half a chunk, on chunk borders,
  // and keeps everything it covered.
  const Eigen::AlignedBox2d grown = policy.next(start, box(4, -1.5, 7.3, 1.5), Eigen::Vector2d(4, 0));
  EXPECT_TRUE(grown.contains(start));
  EXPECT_GE(grown.max().x(), 7.3 + 1.0);
  EXPECT_LT(grown.max().x(), 7.3 + 1.0 + 2.0);
  EXPECT_DOUBLE_EQ(grown.min().y(), -6.0);
  EXPECT_DOUBLE_EQ(grown.max().y(), 6.0);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(onChunks(grown.min()[i], 2.0) && onChunks(grown.max()[i], 2.0)) << i;
  bool capped = true;
  policy.next(start, box(4, -1.5, 7.3, 1.5), Eigen::Vector2d(4, 0), &capped);
  EXPECT_FALSE(capped);
  // No extent yet: the known box with its margin.
  const Eigen::AlignedBox2d first = policy.next(Eigen::AlignedBox2d(), box(0.2, 0.2, 0.8, 0.8), Eigen::Vector2d(0.5, 0.5));
  EXPECT_TRUE(first.contains(box(-0.8, -0.8, 1.8, 1.8)));
}

TEST(GridExtentPolicy, RespectsTheCellCapByRollingAroundTheSensor) {
  GridExtentConfig config = extentConfig();
  config.max_cells = 400 * 400;  // 20 x 20 m at 5 cm
  const GridExtentPolicy policy(config);
  Eigen::AlignedBox2d extent = box(-4, -4, 4, 4);
  bool ever_capped = false;
  for (double x = 0.0; x <= 60.0; x += 0.5) {
    bool capped = false;
    const Eigen::Vector2d sensor(x, 0.0);
    extent = policy.next(extent, box(x, -1.2, x + 3.5, 1.2), sensor, &capped);
    ever_capped |= capped;
    EXPECT_LE(policy.cellsOf(extent), config.max_cells) << "at x = " << x;
    EXPECT_TRUE(extent.contains(sensor)) << "at x = " << x;
  }
  EXPECT_TRUE(ever_capped);
  EXPECT_GT(extent.min().x(), 30.0) << "the capped grid must follow the sensor";
}

TEST(GridExtentPolicy, RollingWindowFollowsTheSensorInChunks) {
  const GridExtentPolicy policy(extentConfig(GridMode::kRolling));
  Eigen::AlignedBox2d extent = box(-6, -6, 6, 6);
  int changes = 0;
  for (double x = 0.0; x <= 30.0; x += 0.1) {
    const Eigen::Vector2d sensor(x, 0.3 * x);
    const Eigen::AlignedBox2d next = policy.next(extent, box(x, -1, x + 3.5, 1), sensor);
    changes += !next.isApprox(extent);
    extent = next;
    EXPECT_DOUBLE_EQ(extent.sizes().x(), 8.0);
    EXPECT_DOUBLE_EQ(extent.sizes().y(), 8.0);
    // Half the window less half a chunk on every side.
    EXPECT_GE((sensor - extent.min()).minCoeff(), 3.0 - 1e-9) << x;
    EXPECT_GE((extent.max() - sensor).minCoeff(), 3.0 - 1e-9) << x;
  }
  // 30 m along x and 9 m along y in 2 m chunks: a re-made grid every chunk crossed, not per cloud.
  EXPECT_LE(changes, 15 + 5 + 1);
  EXPECT_GE(changes, 15);
}

TEST(GridExtentPolicy, ConfigErrorsNameTheParameter) {
  const auto message = [](const GridExtentConfig& config) { return config.validate(); };
  EXPECT_EQ(message(extentConfig()), "");
  GridExtentConfig c = extentConfig();
  c.chunk = 2.01;
  EXPECT_EQ(message(c).rfind("grid_chunk", 0), 0u) << message(c);
  c = extentConfig();
  c.rolling_window_size = 3.0;
  EXPECT_EQ(message(c).rfind("rolling_window_size", 0), 0u) << message(c);
  c = extentConfig(GridMode::kRolling);
  c.max_cells = 60 * 60;  // not even 2 x 2 chunks (80 x 80 cells)
  EXPECT_EQ(message(c).rfind("max_grid_cells", 0), 0u) << message(c);
  c = extentConfig(GridMode::kRolling);
  c.max_cells = 150 * 150;  // 2 x 2 chunks fit, the 8 m window does not
  EXPECT_EQ(message(c).rfind("rolling_window_size", 0), 0u) << message(c);
  EXPECT_THROW(GridExtentPolicy{c}, std::invalid_argument);
  GridMode mode = GridMode::kBounds;
  EXPECT_TRUE(parseGridMode("rolling", &mode));
  EXPECT_EQ(mode, GridMode::kRolling);
  EXPECT_FALSE(parseGridMode("fixed", &mode));
}

TEST(GridReframe, KeepsCellsAtTheirWorldPosition) {
  Grid2D grid(40, 30, 0.05, Eigen::Vector2d(-1.0, 0.5));
  std::mt19937 rng(3);
  for (int8_t& v : grid.cells) v = static_cast<int8_t>(static_cast<int>(rng() % 3) * 50 - 1 + (rng() % 2));
  CellRange kept;
  // Shifted by (-0.35, +0.6) and smaller along y: part of the old grid falls out.
  const Grid2D moved = reframed(grid, box(-1.35, 1.1, 1.65, 1.9), Grid2D::kUnknown, &kept);
  EXPECT_EQ(moved.width, 60);
  EXPECT_EQ(moved.height, 16);
  int compared = 0;
  for (int i = 0; i < static_cast<int>(moved.size()); ++i) {
    const Eigen::Vector2d c = moved.cellCenter(i);
    const Eigen::Vector2i old_cell = grid.cellOf(c);
    if (grid.inBounds(old_cell)) {
      EXPECT_EQ(moved.cells[i], grid.at(old_cell)) << c.transpose();
      ++compared;
    } else {
      EXPECT_EQ(moved.cells[i], Grid2D::kUnknown) << c.transpose();
    }
  }
  EXPECT_EQ(compared, 40 * 16);
  EXPECT_EQ(kept.first, Eigen::Vector2i(7, 0));
  EXPECT_EQ(kept.last, Eigen::Vector2i(46, 15));
  int outside = 0;
  for (const CellRange& r : cellsOutside(moved.width, moved.height, kept))
    outside += (r.last.x() - r.first.x() + 1) * (r.last.y() - r.first.y() + 1);
  EXPECT_EQ(outside, 60 * 16 - 40 * 16);
  EXPECT_THROW(reframed(grid, box(-1.02, 0.5, 1.0, 1.0)), std::invalid_argument);  // not whole cells
}

TEST(GridReframe, GrowingMapEqualsAFreshProjectionAndCoversTheDrive) {
  ObstacleMapper mapper(mapperConfig());
  const OctomapGridProjector projector(projectionConfig());
  const GridExtentPolicy policy(extentConfig());
  ProjectedGrids grids = projector.project(mapper.tree(), Eigen::Vector2d(-6, -6), Eigen::Vector2d(6, 6));
  const int reframes = driveCorridor(mapper, projector, policy, grids, 24.0f);
  // 24 m driven, seen 3 m ahead, from the start extent's x = 6 to 27: re-made about once per
  // 2 m chunk (about 11 times), not per cloud (97).
  EXPECT_GE(reframes, 6);
  EXPECT_LE(reframes, 13);
  const Eigen::AlignedBox2d extent = extentOf(grids.occupancy);
  EXPECT_GE(extent.max().x(), 24.0 + 3.0);
  EXPECT_DOUBLE_EQ(extent.min().x(), -6.0);  // it only grew
  // Every cell equals what a projection of the whole tree over the final extent gives.
  const ProjectedGrids fresh = projector.project(mapper.tree(), extent.min(), extent.max());
  ASSERT_EQ(fresh.occupancy.width, grids.occupancy.width);
  EXPECT_EQ(grids.occupancy.origin, fresh.occupancy.origin);
  EXPECT_EQ(grids.occupancy.cells, fresh.occupancy.cells);
  EXPECT_EQ(grids.inflated.cells, fresh.inflated.cells);
  // The posts seen along the way are where they are in the world.
  for (double x = 2.0; x <= 26.0; x += 2.0) {
    const int8_t v = grids.occupancy.at(grids.occupancy.cellOf(Eigen::Vector2d(x + 0.02, 0.62)));
    EXPECT_EQ(v, Grid2D::kOccupied) << "post at x = " << x;
  }
}

TEST(GridReframe, RollingWindowDropsFarCellsAndGetsThemBackFromTheTree) {
  ObstacleMapper mapper(mapperConfig());
  const OctomapGridProjector projector(projectionConfig());
  const GridExtentPolicy policy(extentConfig(GridMode::kRolling));
  ProjectedGrids grids = projector.project(mapper.tree(), Eigen::Vector2d(-4, -4), Eigen::Vector2d(4, 4));
  driveCorridor(mapper, projector, policy, grids, 20.0f);
  const Eigen::AlignedBox2d extent = extentOf(grids.occupancy);
  EXPECT_DOUBLE_EQ(extent.sizes().x(), 8.0);
  EXPECT_GT(extent.min().x(), 14.0);
  EXPECT_FALSE(grids.occupancy.contains(Eigen::Vector2d(2.02, 0.62))) << "the first post should have rolled out";
  EXPECT_EQ(grids.occupancy.size(), 160u * 160u);
  // Back at the start: the post is in the grid again, from the OctoMap.
  projector.reframe(mapper.tree(), grids, box(-2, -4, 6, 4));
  EXPECT_EQ(grids.occupancy.at(grids.occupancy.cellOf(Eigen::Vector2d(2.02, 0.62))), Grid2D::kOccupied);
  const ProjectedGrids fresh = projector.project(mapper.tree(), Eigen::Vector2d(-2, -4), Eigen::Vector2d(6, 4));
  EXPECT_EQ(grids.occupancy.cells, fresh.occupancy.cells);
  EXPECT_EQ(grids.inflated.cells, fresh.inflated.cells);
}

TEST(GridReframe, CoveringPointsGrowsThePlannersGridToAnOffMapGoal) {
  Grid2D grid(160, 160, 0.05, Eigen::Vector2d(-4.0, -4.0), Grid2D::kFree);
  grid.at(Eigen::Vector2i(100, 80)) = Grid2D::kOccupied;
  const Eigen::Vector2d start(0, 0), goal(18, 0.3);
  // On the map: the grid itself.
  const Grid2D same = coveringPoints(grid, {start, Eigen::Vector2d(2, 2)}, 1.0, 4000000);
  EXPECT_EQ(same.origin, grid.origin);
  EXPECT_EQ(same.width, grid.width);
  const Grid2D grown = coveringPoints(grid, {start, goal}, 1.0, 4000000);
  EXPECT_TRUE(grown.contains(goal + Eigen::Vector2d(0.99, 0.99)));
  EXPECT_EQ(grown.origin, grid.origin);
  EXPECT_EQ(grown.at(grown.cellOf(grid.cellCenter(Eigen::Vector2i(100, 80)))), Grid2D::kOccupied);
  EXPECT_EQ(grown.at(grown.cellOf(Eigen::Vector2d(10, 0))), Grid2D::kUnknown);
  // Beyond the cap: the grid itself, the goal stays off the map.
  const Grid2D capped = coveringPoints(grid, {start, Eigen::Vector2d(20000, 0)}, 1.0, 4000000);
  EXPECT_FALSE(capped.contains(Eigen::Vector2d(20000, 0)));
  EXPECT_EQ(capped.width, grid.width);
}

TEST(ObstacleMapper, SavedOctomapLoadsBackWithItsKnownBounds) {
  ObstacleMapper mapper(mapperConfig());
  for (float x = 0.0f; x <= 6.0f; x += 0.5f) mapper.insertCloud(corridorView(x), Eigen::Vector3f(x, 0.0f, 0.8f));
  const std::string path = ::testing::TempDir() + "wheelchair_nav_test_map.bt";
  ASSERT_TRUE(mapper.tree().writeBinaryConst(path));
  ObstacleMapper loaded(mapperConfig());
  EXPECT_TRUE(loaded.knownBounds().isEmpty());
  ASSERT_EQ(loaded.load(path), "");
  const Eigen::AlignedBox3f known = loaded.knownBounds();
  EXPECT_TRUE(known.isApprox(mapper.knownBounds()));
  EXPECT_GT(known.max().x(), 8.5f);
  EXPECT_LT(known.min().x(), 0.1f);
  const OctomapGridProjector projector(projectionConfig());
  EXPECT_EQ(projector.projectOccupancy(loaded.tree(), Eigen::Vector2d(-1, -2), Eigen::Vector2d(10, 2)).cells,
            projector.projectOccupancy(mapper.tree(), Eigen::Vector2d(-1, -2), Eigen::Vector2d(10, 2)).cells);

  ObstacleMapperConfig coarse = mapperConfig();
  coarse.resolution = 0.1;
  ObstacleMapper other(coarse);
  const std::string why = other.load(path);
  EXPECT_NE(why.find("0.05 m voxels"), std::string::npos) << why;
  EXPECT_NE(other.load("/nonexistent_dir/map.bt").find("cannot read"), std::string::npos);
  std::remove(path.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
