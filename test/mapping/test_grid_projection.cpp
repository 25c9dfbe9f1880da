// OctoMap -> 2-D grid: ray-cast mapping of a synthetic scene (floor, a wall-like box face,
// an overhang above the chair), projection of the height band, exact inflation.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_inflator.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"

using namespace wheelchair_nav;

namespace {

const Eigen::Vector3f kSensor(0.0f, 0.0f, 1.5f);
// The box's face towards the sensor: x = 2.02 (inside the voxel column [2.00, 2.05)),
// y in (-0.2, 0.2), z from the floor to 1 m.
constexpr float kFaceX = 2.02f;
constexpr float kFaceHalfWidth = 0.19f;
constexpr float kFaceTop = 1.0f;
// A shelf board above the band (z 1.70-1.75) at x in [1.0, 1.2], y in [-1, -0.6].
constexpr float kShelfZ = 1.72f;

/// Whether the straight ray from the sensor to p passes through the box face first.
bool occludedByFace(const Eigen::Vector3f& p) {
  if (p.x() <= kFaceX) return false;
  const float t = (kFaceX - kSensor.x()) / (p.x() - kSensor.x());
  const Eigen::Vector3f hit = kSensor + t * (p - kSensor);
  return std::abs(hit.y()) < kFaceHalfWidth + 0.01f && hit.z() < kFaceTop;
}

/// Floor points (z = 0) over x in [0.3, 4], |y| <= 1.5 that the sensor sees, the box face and
/// the shelf's underside, 1 cm apart.
std::vector<Eigen::Vector3f> syntheticScene() {
  std::vector<Eigen::Vector3f> points;
  for (float x = 0.3f; x <= 4.0f; x += 0.01f)
    for (float y = -1.5f; y <= 1.5f; y += 0.01f) {
      const Eigen::Vector3f p(x, y, 0.0f);  // the shelf, above the sensor, hides none of them
      if (!occludedByFace(p)) points.push_back(p);
    }
  for (float y = -kFaceHalfWidth; y <= kFaceHalfWidth + 1e-4f; y += 0.01f)
    for (float z = 0.0f; z <= kFaceTop + 1e-4f; z += 0.01f) points.emplace_back(kFaceX, y, z);
  for (float x = 1.0f; x <= 1.2f; x += 0.01f)
    for (float y = -1.0f; y <= -0.6f; y += 0.01f) points.emplace_back(x, y, kShelfZ);
  return points;
}

ObstacleMapperConfig mapperConfig() {
  ObstacleMapperConfig config;
  config.resolution = 0.05;
  config.max_range = 6.0;
  config.discretize = false;  // exact rays: the test's expectations are about geometry
  return config;
}

GridProjectionConfig projectionConfig(double inflation_radius) {
  GridProjectionConfig config;
  config.height_min = 0.10;
  config.height_max = 1.50;
  config.resolution = 0.05;
  config.inflation_radius = inflation_radius;
  return config;
}

int8_t valueAt(const Grid2D& grid, double x, double y) { return grid.at(grid.cellOf(Eigen::Vector2d(x, y))); }

/// The projected grid of the synthetic scene over x in [-0.5, 4.5], |y| <= 2.
ProjectedGrids projectScene(double inflation_radius, bool discretize = false) {
  ObstacleMapperConfig config = mapperConfig();
  config.discretize = discretize;
  ObstacleMapper mapper(config);
  mapper.insertCloud(syntheticScene(), kSensor);
  const OctomapGridProjector projector(projectionConfig(inflation_radius));
  return projector.project(mapper.tree(), Eigen::Vector2d(-0.5, -2.0), Eigen::Vector2d(4.5, 2.0));
}

bool inFaceColumn(const Eigen::Vector2d& c) { return c.x() > 2.0 && c.x() < 2.05 && std::abs(c.y()) < 0.2; }

}  // namespace

TEST(Grid2D, CellConversionsAndBounds) {
  const Grid2D grid(40, 20, 0.05, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_EQ(grid.size(), 800u);
  EXPECT_EQ(grid.cells.front(), Grid2D::kUnknown);
  EXPECT_EQ(grid.cellOf(Eigen::Vector2d(-1.0, 2.0)), Eigen::Vector2i(0, 0));
  EXPECT_EQ(grid.cellOf(Eigen::Vector2d(-0.951, 2.051)), Eigen::Vector2i(0, 1));
  EXPECT_EQ(grid.cellOf(Eigen::Vector2d(-1.001, 2.0)), Eigen::Vector2i(-1, 0));
  EXPECT_TRUE(grid.cellCenter(Eigen::Vector2i(3, 2)).isApprox(Eigen::Vector2d(-1.0 + 0.175, 2.0 + 0.125)));
  EXPECT_TRUE(grid.contains(Eigen::Vector2d(0.99, 2.99)));
  EXPECT_FALSE(grid.contains(Eigen::Vector2d(1.0, 2.5)));  // the upper border belongs to the next cell
  EXPECT_FALSE(grid.inBounds(40, 0));
  EXPECT_FALSE(grid.contains(Eigen::Vector2d(std::nan(""), 2.5)));
  EXPECT_EQ(grid.cellOfIndex(grid.index(7, 11)), Eigen::Vector2i(7, 11));
  EXPECT_THROW(Grid2D(0, 5, 0.05, Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(Grid2D(5, 5, -0.05, Eigen::Vector2d::Zero()), std::invalid_argument);

  const Grid2D covering = Grid2D::covering(Eigen::Vector2d(-0.51, 0.02), Eigen::Vector2d(1.0, 0.5), 0.05);
  EXPECT_TRUE(covering.origin.isApprox(Eigen::Vector2d(-0.55, 0.0)));
  EXPECT_EQ(covering.width, 31);
  EXPECT_EQ(covering.height, 10);
}

TEST(ObstacleMapper, SkipsNonFinitePointsAndRejectsBadConfig) {
  ObstacleMapper mapper(mapperConfig());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> points{{1.0f, 0.0f, 0.5f}, {nan, 0.0f, 0.5f}, {1.0f, std::numeric_limits<float>::infinity(), 0.5f}};
  EXPECT_EQ(mapper.insertCloud(points, kSensor), 1u);
  octomap::OcTreeNode* node = mapper.tree().search(1.0, 0.0, 0.5);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(mapper.tree().isNodeOccupied(node));

  Eigen::Matrix3Xf matrix(3, 2);
  matrix << 0.0f, nan, 1.0f, 0.0f, 0.5f, 0.0f;
  EXPECT_EQ(mapper.insertCloud(matrix, kSensor), 1u);

  for (const auto& [name, tweak] : std::vector<std::pair<std::string, void (*)(ObstacleMapperConfig&)>>{
           {"resolution", [](ObstacleMapperConfig& c) { c.resolution = 0.0; }},
           {"prob_hit", [](ObstacleMapperConfig& c) { c.prob_hit = 0.4; }},
           {"prob_miss", [](ObstacleMapperConfig& c) { c.prob_miss = 0.6; }},
           {"clamping_max", [](ObstacleMapperConfig& c) { c.clamping_max = 0.05; }}}) {
    ObstacleMapperConfig config = mapperConfig();
    tweak(config);
    try {
      ObstacleMapper bad(config);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(ObstacleMapper, PointsBeyondMaxRangeOnlyClear) {
  ObstacleMapperConfig config = mapperConfig();
  config.max_range = 2.0;
  ObstacleMapper mapper(config);
  mapper.insertCloud(std::vector<Eigen::Vector3f>{{3.0f, 0.0f, 1.5f}}, kSensor);
  const octomap::OcTreeNode* end = mapper.tree().search(3.0, 0.0, 1.5);
  EXPECT_TRUE(end == nullptr || !mapper.tree().isNodeOccupied(end));
  const octomap::OcTreeNode* near = mapper.tree().search(1.5, 0.0, 1.5);
  ASSERT_NE(near, nullptr);
  EXPECT_FALSE(mapper.tree().isNodeOccupied(near));
  EXPECT_EQ(mapper.tree().search(2.5, 0.0, 1.5), nullptr);  // past max_range: untouched
}

TEST(GridProjection, MarksTheBoxNotTheFloorNorTheOverhang) {
  const Grid2D grid = projectScene(0.0).occupancy;
  int occupied = 0;
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    const Eigen::Vector2d c = grid.cellCenter(i);
    if (inFaceColumn(c)) {
      EXPECT_EQ(grid.cells[i], Grid2D::kOccupied) << "face cell at " << c.transpose();
    } else {
      EXPECT_NE(grid.cells[i], Grid2D::kOccupied) << "cell at " << c.transpose();
    }
    occupied += grid.cells[i] == Grid2D::kOccupied;
  }
  EXPECT_EQ(occupied, 8);  // one voxel column deep, 8 voxels (40 cm) wide
}

TEST(GridProjection, RayCastingClearsFreeSpaceAndLeavesTheShadowUnknown) {
  const Grid2D grid = projectScene(0.0).occupancy;
  // Between the sensor and the face, and over the seen floor: rays crossed the band there.
  for (double x = 0.5; x < 1.95; x += 0.05) EXPECT_EQ(valueAt(grid, x, 0.01), Grid2D::kFree) << x;
  EXPECT_EQ(valueAt(grid, 3.0, 1.0), Grid2D::kFree);
  // Under the overhang: free (the board is above the band, the rays below it cleared it).
  EXPECT_EQ(valueAt(grid, 1.1, -0.8), Grid2D::kFree);
  // Right behind the face: no ray crossed it.
  for (double x = 2.1; x < 3.0; x += 0.05) EXPECT_EQ(valueAt(grid, x, 0.01), Grid2D::kUnknown) << x;
  // Outside everything the sensor saw.
  EXPECT_EQ(valueAt(grid, -0.3, 1.8), Grid2D::kUnknown);
  EXPECT_EQ(valueAt(grid, 4.3, 0.0), Grid2D::kUnknown);
}

TEST(GridProjection, DiscretizedInsertionMarksTheSameObstacles) {
  const Grid2D exact = projectScene(0.0, false).occupancy;
  const Grid2D discrete = projectScene(0.0, true).occupancy;
  ASSERT_EQ(exact.size(), discrete.size());
  for (size_t i = 0; i < exact.size(); ++i)
    EXPECT_EQ(exact.cells[i] == Grid2D::kOccupied, discrete.cells[i] == Grid2D::kOccupied) << i;
}

TEST(GridProjection, InflatedSceneGrowsTheFaceByTheRadius) {
  const ProjectedGrids grids = projectScene(0.30);
  ASSERT_EQ(grids.occupancy.size(), grids.inflated.size());
  for (int i = 0; i < static_cast<int>(grids.inflated.size()); ++i) {
    // Distance from this cell's centre to the nearest face cell centre.
    const Eigen::Vector2d c = grids.inflated.cellCenter(i);
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < static_cast<int>(grids.occupancy.size()); ++j)
      if (grids.occupancy.cells[j] == Grid2D::kOccupied) nearest = std::min(nearest, (grids.occupancy.cellCenter(j) - c).norm());
    if (nearest <= 0.30 + 1e-9) {
      EXPECT_EQ(grids.inflated.cells[i], Grid2D::kOccupied) << c.transpose();
    } else {
      EXPECT_EQ(grids.inflated.cells[i], grids.occupancy.cells[i]) << c.transpose();
    }
  }
}

TEST(GridProjection, IncrementalUpdateEqualsFullProjection) {
  ObstacleMapper mapper(mapperConfig());
  mapper.insertCloud(syntheticScene(), kSensor);
  const OctomapGridProjector projector(projectionConfig(0.3));
  const Eigen::Vector2d min(-0.5, -2.0), max(4.5, 2.0);
  ProjectedGrids grids = projector.project(mapper.tree(), min, max);
  // A second view from elsewhere: a post at (1.0, 1.5) seen from (0.5, 0.5) clears and marks
  // part of the area again.
  std::vector<Eigen::Vector3f> post;
  for (float a = 0.0f; a < 6.3f; a += 0.05f)
    for (float z = 0.0f; z < 1.2f; z += 0.02f) post.emplace_back(1.0f + 0.1f * std::cos(a), 1.5f + 0.1f * std::sin(a), z);
  mapper.insertCloud(post, Eigen::Vector3f(0.5f, 0.5f, 1.0f));
  const Eigen::AlignedBox3f& changed = mapper.lastUpdateBounds();
  ASSERT_FALSE(changed.isEmpty());
  EXPECT_LT(changed.max().x(), 1.3f);  // far smaller than the grid
  projector.update(mapper.tree(), grids, changed.min().head<2>().cast<double>(), changed.max().head<2>().cast<double>());
  const ProjectedGrids full = projector.project(mapper.tree(), min, max);
  EXPECT_EQ(grids.occupancy.cells, full.occupancy.cells);
  EXPECT_EQ(grids.inflated.cells, full.inflated.cells);
  EXPECT_EQ(valueAt(grids.occupancy, 1.0, 1.41), Grid2D::kOccupied);
}

TEST(GridProjection, CoarserGridMarksEveryCellALeafTouches) {
  ObstacleMapper mapper(mapperConfig());
  mapper.insertCloud(syntheticScene(), kSensor);
  GridProjectionConfig config = projectionConfig(0.0);
  config.resolution = 0.1;  // two voxel columns per cell: the general (non-key) path
  const Grid2D grid = OctomapGridProjector(config).projectOccupancy(mapper.tree(), Eigen::Vector2d(-0.5, -2.0),
                                                                    Eigen::Vector2d(4.5, 2.0));
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    const Eigen::Vector2d c = grid.cellCenter(i);
    const bool face = c.x() > 2.0 && c.x() < 2.1 && std::abs(c.y()) < 0.2;  // cells [2.0, 2.1) x [-0.2, 0.2)
    EXPECT_EQ(grid.cells[i] == Grid2D::kOccupied, face) << c.transpose();
  }
}

TEST(GridInflator, RadiusIsExactToACell) {
  // One obstacle cell in the middle: the inflated disc is every cell with dx^2 + dy^2 <= r^2.
  for (const double radius_cells : {0.0, 1.0, 3.0, 5.0, 5.4, 7.5}) {
    Grid2D grid(31, 31, 0.05, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
    grid.at(Eigen::Vector2i(15, 15)) = Grid2D::kOccupied;
    grid.at(Eigen::Vector2i(0, 0)) = Grid2D::kUnknown;
    GridInflationConfig config;
    config.inflation_radius = radius_cells * 0.05;
    const Grid2D inflated = GridInflator(config).inflate(grid);
    for (int y = 0; y < 31; ++y)
      for (int x = 0; x < 31; ++x) {
        const int d2 = (x - 15) * (x - 15) + (y - 15) * (y - 15);
        const int8_t expected = d2 <= radius_cells * radius_cells + 1e-9 ? Grid2D::kOccupied : grid.at({x, y});
        EXPECT_EQ(inflated.at({x, y}), expected) << "r " << radius_cells << " cell " << x << "," << y;
      }
  }
}

TEST(GridInflator, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Grid2D grid(37, 23, 0.1, Eigen::Vector2d(-1.0, 3.0), Grid2D::kFree);
    for (int8_t& v : grid.cells) {
      const unsigned r = rng() % 100;
      v = r < 3 ? Grid2D::kOccupied : (r < 10 ? Grid2D::kUnknown : (r < 12 ? int8_t{60} : Grid2D::kFree));
    }
    GridInflationConfig config;
    config.inflation_radius = 0.05 + 0.04 * trial;
    const Grid2D inflated = GridInflator(config).inflate(grid);
    for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
      bool near = false;
      for (int j = 0; j < static_cast<int>(grid.size()) && !near; ++j)
        near = grid.cells[j] >= 50 && (grid.cellCenter(i) - grid.cellCenter(j)).norm() <= config.inflation_radius + 1e-9;
      EXPECT_EQ(inflated.cells[i], near ? Grid2D::kOccupied : grid.cells[i]) << "trial " << trial << " cell " << i;
    }
  }
}

TEST(GridProjection, ConfigErrorsNameTheParameter) {
  const auto message = [](GridProjectionConfig config) -> std::string {
    try {
      OctomapGridProjector projector(config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  GridProjectionConfig config = projectionConfig(0.3);
  config.height_max = config.height_min;
  EXPECT_NE(message(config).find("height_max"), std::string::npos);
  config = projectionConfig(0.3);
  config.resolution = 0.0;
  EXPECT_NE(message(config).find("resolution"), std::string::npos);
  config = projectionConfig(-0.1);
  EXPECT_NE(message(config).find("inflation_radius"), std::string::npos);
  GridInflationConfig inflation;
  inflation.occupied_threshold = 0;
  EXPECT_THROW(GridInflator{inflation}, std::invalid_argument);
}

TEST(GridProjection, EmptyTreeGivesAnUnknownGrid) {
  octomap::OcTree tree(0.05);
  const OctomapGridProjector projector(projectionConfig(0.3));
  const ProjectedGrids grids = projector.project(tree, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_EQ(grids.occupancy.width, 20);
  for (int8_t v : grids.inflated.cells) EXPECT_EQ(v, Grid2D::kUnknown);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
