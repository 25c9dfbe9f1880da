// Exact segment checks and the OMPL smoother on seeded random clutter: never longer, same
// end points, and every densely sampled point of the result free.
#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_inflator.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"
#include "wheelchair_nav/planning/path_smoother.hpp"
#include "wheelchair_nav/simulation/random_clutter.hpp"
#include "wheelchair_nav/planning/rrt_star_planner.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"

using namespace wheelchair_nav;

namespace {

/// Inflated 10 x 10 m, 5 cm grid of the seed's clutter.
Grid2D clutteredGrid(uint64_t seed, double inflation_radius = 0.3) {
  Grid2D grid(200, 200, 0.05, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  ClutterConfig clutter;
  clutter.boxes = 16;
  clutter.cylinders = 10;
  rasterizeFootprints(randomClutterWorld(clutter, seed), grid);
  GridInflationConfig inflation;
  inflation.inflation_radius = inflation_radius;
  return GridInflator(inflation).inflate(grid);
}

/// Every point every step along the path is on a free cell (the point's own cell).
bool denselyFree(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path, double step) {
  const CellTraversability rule;
  for (size_t i = 1; i < path.size(); ++i) {
    const double length = (path[i] - path[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k <= n; ++k)
      if (!rule.isFree(grid, Eigen::Vector2d(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / n)))) return false;
  }
  return true;
}

/// A random free cell centre plus a random offset inside the cell.
Eigen::Vector2d randomFreePoint(const Grid2D& grid, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> cell(0, static_cast<int>(grid.size()) - 1);
  std::uniform_real_distribution<double> offset(-0.45, 0.45);
  for (;;) {
    const int i = cell(rng);
    if (grid.cells[i] == Grid2D::kFree) return grid.cellCenter(i) + grid.resolution * Eigen::Vector2d(offset(rng), offset(rng));
  }
}

}  // namespace

TEST(GridPathCheck, SegmentsTouchingBlockedCellsCollide) {
  Grid2D grid(10, 10, 1.0, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  grid.at(Eigen::Vector2i(4, 4)) = Grid2D::kOccupied;
  grid.at(Eigen::Vector2i(5, 5)) = Grid2D::kOccupied;
  const CellTraversability rule;
  // Through the corner the two blocked cells share.
  EXPECT_FALSE(segmentIsFree(grid, rule, {4.5, 5.5}, {5.5, 4.5}));
  // Along the top border of (4, 4).
  EXPECT_FALSE(segmentIsFree(grid, rule, {1.0, 5.0}, {4.5, 5.0}));
  // Clipping (4, 4)'s lower-left corner by a micrometre, and passing it by a tenth of a millimetre.
  EXPECT_FALSE(segmentIsFree(grid, rule, {3.0, 5.0 + 1e-6}, {5.0 + 1e-6, 3.0}));
  EXPECT_TRUE(segmentIsFree(grid, rule, {3.0, 5.0 - 1e-4}, {5.0 - 1e-4, 3.0}));
  EXPECT_TRUE(segmentIsFree(grid, rule, {0.5, 0.5}, {9.5, 0.5}));
  EXPECT_TRUE(segmentIsFree(grid, rule, {0.5, 9.5}, {0.5, 0.5}));  // vertical, downwards
  EXPECT_FALSE(segmentIsFree(grid, rule, {4.5, 0.5}, {4.5, 9.5}));
  // Leaving the map, or on its outer border.
  EXPECT_FALSE(segmentIsFree(grid, rule, {0.5, 0.5}, {-0.5, 0.5}));
  EXPECT_FALSE(segmentIsFree(grid, rule, {0.0, 0.5}, {2.0, 0.5}));
  EXPECT_FALSE(pathIsFree(grid, rule, {}));
  EXPECT_TRUE(pathIsFree(grid, rule, {{2.5, 2.5}}));
  EXPECT_FALSE(pathIsFree(grid, rule, {{4.5, 4.5}}));
  EXPECT_NEAR(pathLength({{0, 0}, {3, 4}, {3, 5}}), 6.0, 1e-12);

  // Against dense sampling on random segments: exact-free implies every sample free.
  std::mt19937_64 rng(3);
  const Grid2D cluttered = clutteredGrid(5);
  int free_segments = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d a = randomFreePoint(cluttered, rng);
    const Eigen::Vector2d b = a + Eigen::Vector2d(std::uniform_real_distribution<double>(-1.5, 1.5)(rng),
                                                  std::uniform_real_distribution<double>(-1.5, 1.5)(rng));
    if (segmentIsFree(cluttered, rule, a, b)) {
      ++free_segments;
      EXPECT_TRUE(denselyFree(cluttered, {a, b}, 0.001)) << a.transpose() << " -> " << b.transpose();
    }
  }
  EXPECT_GT(free_segments, 500);
}

TEST(PathSmoother, ShorterFreeAndSameEndsOnRandomClutter) {
  AStarPlanner astar(AStarConfig{});
  const PathSmoother smoother(PathSmootherConfig{});
  int smoothed = 0, bspline = 0;
  double astar_length = 0.0, smooth_length = 0.0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const Grid2D grid = clutteredGrid(seed);
    std::mt19937_64 rng(seed * 7919);
    for (int pair = 0; pair < 3; ++pair) {
      const Eigen::Vector2d start = randomFreePoint(grid, rng), goal = randomFreePoint(grid, rng);
      const AStarResult plan = astar.plan(grid, start, goal);
      if (plan.status != PlanStatus::kSuccess) continue;
      const SmoothedPath result = smoother.smooth(grid, plan.path);
      ASSERT_TRUE(result.input_free) << "seed " << seed;
      ASSERT_GE(result.waypoints.size(), 2u);
      EXPECT_EQ(result.waypoints.front(), start) << "seed " << seed;
      EXPECT_EQ(result.waypoints.back(), goal) << "seed " << seed;
      EXPECT_LE(result.length, result.input_length + 1e-9) << "seed " << seed;
      EXPECT_NEAR(result.input_length, pathLength(plan.path), 1e-9);
      EXPECT_TRUE(pathIsFree(grid, CellTraversability{}, result.waypoints)) << "seed " << seed;
      EXPECT_TRUE(denselyFree(grid, result.waypoints, 0.002)) << "seed " << seed << " stage " << toString(result.stage);
      ++smoothed;
      bspline += result.stage == SmoothedPath::Stage::kBSpline;
      astar_length += result.input_length;
      smooth_length += result.length;
    }
  }
  EXPECT_GT(smoothed, 80);
  EXPECT_GT(bspline, smoothed / 2) << "the B-spline result should usually survive the final check";
  EXPECT_LT(smooth_length, 0.97 * astar_length);  // staircases lose a few percent
}

TEST(PathSmoother, SampledMotionChecksAndSpacingStayFree) {
  AStarPlanner astar(AStarConfig{});
  PathSmootherConfig sampled;
  sampled.motion_check = GridMotionCheck::kSampled;
  PathSmootherConfig spaced;
  spaced.waypoint_spacing = 0.5;
  const PathSmoother sampled_smoother(sampled), spaced_smoother(spaced);
  for (uint64_t seed = 100; seed < 115; ++seed) {
    const Grid2D grid = clutteredGrid(seed);
    std::mt19937_64 rng(seed);
    const Eigen::Vector2d start = randomFreePoint(grid, rng), goal = randomFreePoint(grid, rng);
    const AStarResult plan = astar.plan(grid, start, goal);
    if (plan.status != PlanStatus::kSuccess) continue;
    for (const PathSmoother* smoother : {&sampled_smoother, &spaced_smoother}) {
      const SmoothedPath result = smoother->smooth(grid, plan.path);
      EXPECT_EQ(result.waypoints.front(), start);
      EXPECT_EQ(result.waypoints.back(), goal);
      EXPECT_LE(result.length, result.input_length + 1e-9);
      EXPECT_TRUE(denselyFree(grid, result.waypoints, 0.002)) << "seed " << seed;
    }
    // Re-spacing leaves far fewer waypoints than A*'s one per cell, none farther apart than asked.
    const SmoothedPath spaced_path = spaced_smoother.smooth(grid, plan.path);
    EXPECT_LT(spaced_path.waypoints.size(), plan.path.size() / 3);
    for (size_t i = 1; i < spaced_path.waypoints.size(); ++i)
      EXPECT_LE((spaced_path.waypoints[i] - spaced_path.waypoints[i - 1]).norm(), spaced.waypoint_spacing + 1e-9);
  }
}

TEST(PathSmoother, StraightTwoPointPathIsOnlyRespaced) {
  const Grid2D grid(40, 20, 0.1, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  PathSmootherConfig config;
  config.waypoint_spacing = 0.7;
  const SmoothedPath result = PathSmoother(config).smooth(grid, {{0.25, 1.0}, {3.75, 1.0}});
  EXPECT_EQ(result.stage, SmoothedPath::Stage::kInput);
  ASSERT_EQ(result.waypoints.size(), 6u);  // 3.5 m in five 0.7 m legs
  EXPECT_NEAR(result.waypoints[1].x(), 0.95, 1e-12);
  EXPECT_EQ(result.waypoints.back(), Eigen::Vector2d(3.75, 1.0));
  EXPECT_NEAR(result.length, 3.5, 1e-12);
}

TEST(PathSmoother, CollidingInputIsReturnedUnchanged) {
  Grid2D grid(20, 20, 0.1, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  grid.at(Eigen::Vector2i(10, 10)) = Grid2D::kOccupied;
  const std::vector<Eigen::Vector2d> through{{0.55, 1.05}, {1.05, 1.05}, {1.95, 1.05}};
  const SmoothedPath result = PathSmoother(PathSmootherConfig{}).smooth(grid, through);
  EXPECT_FALSE(result.input_free);
  EXPECT_EQ(result.stage, SmoothedPath::Stage::kInput);
  EXPECT_EQ(result.waypoints, through);
}

TEST(PathSmoother, ConfigErrorsNameTheParameter) {
  PathSmootherConfig config;
  config.waypoint_spacing = -1.0;
  EXPECT_TRUE(test::throwsMentioning<std::invalid_argument>([&] { PathSmoother smoother(config); }, {"waypoint_spacing"}));
  config = PathSmootherConfig{};
  config.motion_resolution_cells = 0.0;
  EXPECT_THROW(PathSmoother{config}, std::invalid_argument);
  RrtStarConfig rrt;
  rrt.time_limit = 0.0;
  EXPECT_TRUE(test::throwsMentioning<std::invalid_argument>([&] { RrtStarPlanner planner(rrt); }, {"time_limit"}));
}

TEST(RrtStarPlanner, FindsAFreePathAndReportsInvalidQueries) {
  const Grid2D grid = clutteredGrid(2);
  std::mt19937_64 rng(2);
  RrtStarConfig config;
  config.time_limit = 0.3;
  const RrtStarPlanner planner(config);
  int solved = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d start = randomFreePoint(grid, rng), goal = randomFreePoint(grid, rng);
    if (AStarPlanner(AStarConfig{}).plan(grid, start, goal).status != PlanStatus::kSuccess) continue;
    const RrtStarResult result = planner.plan(grid, start, goal);
    if (result.status != PlanStatus::kSuccess) continue;  // sampling may miss a narrow passage
    ++solved;
    EXPECT_TRUE(result.path.front().isApprox(start));
    EXPECT_LT((result.path.back() - goal).norm(), 1e-6);
    EXPECT_TRUE(pathIsFree(grid, CellTraversability{}, result.path));
    EXPECT_GE(result.first_solution_time, 0.0);
    EXPECT_LE(result.first_solution_time, result.solve_time);
  }
  EXPECT_GE(solved, 1);
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(5.0, 5.0)).status, PlanStatus::kStartInvalid);
  EXPECT_EQ(planner.plan(grid, randomFreePoint(grid, rng), Eigen::Vector2d(50.0, 5.0)).status, PlanStatus::kGoalInvalid);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // RRT* reports every solve at info level
  return RUN_ALL_TESTS();
}
