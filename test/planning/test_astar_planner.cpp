// A* on the grid: octile optimality, gaps, invalid queries, corner cutting, unknown space,
// and optimality against a plain Dijkstra on random grids.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kRes = 0.05;
const double kSqrt2 = std::sqrt(2.0);

Grid2D freeGrid(int width, int height, int8_t fill = Grid2D::kFree) {
  return Grid2D(width, height, kRes, Eigen::Vector2d(-1.0, -2.0), fill);
}

Eigen::Vector2d center(const Grid2D& grid, int x, int y) { return grid.cellCenter(Eigen::Vector2i(x, y)); }

AStarConfig defaultConfig() { return AStarConfig{}; }

/// Reference: Dijkstra with the same moves and costs (corner cutting off, unknown free).
double dijkstraCost(const Grid2D& grid, const Eigen::Vector2i& from, const Eigen::Vector2i& to) {
  const CellTraversability rule;
  std::vector<double> dist(grid.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[grid.index(from)] = 0.0;
  open.push({0.0, grid.index(from)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Eigen::Vector2i c = grid.cellOfIndex(i);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Eigen::Vector2i n = c + Eigen::Vector2i(dx, dy);
        if (!rule.isFree(grid, n)) continue;
        if (dx != 0 && dy != 0 &&
            !(rule.isFree(grid, Eigen::Vector2i(c.x() + dx, c.y())) && rule.isFree(grid, Eigen::Vector2i(c.x(), c.y() + dy))))
          continue;
        const double nd = d + ((dx != 0 && dy != 0) ? kSqrt2 : 1.0);
        if (nd < dist[grid.index(n)]) {
          dist[grid.index(n)] = nd;
          open.push({nd, grid.index(n)});
        }
      }
  }
  return dist[grid.index(to)];
}

}  // namespace

TEST(AStarPlanner, StraightLineOnEmptyGridHasOctileLength) {
  const Grid2D grid = freeGrid(100, 80);
  AStarPlanner planner(defaultConfig());
  const Eigen::Vector2d start = center(grid, 10, 10), goal = center(grid, 70, 35);
  const AStarResult result = planner.plan(grid, start, goal);
  ASSERT_EQ(result.status, PlanStatus::kSuccess);
  const double octile = (60 - 25) + 25 * kSqrt2;
  EXPECT_NEAR(result.cost, octile, 1e-3);
  EXPECT_NEAR(pathLength(result.path), octile * kRes, 1e-4);
  EXPECT_TRUE(result.path.front().isApprox(start));
  EXPECT_TRUE(result.path.back().isApprox(goal));
  EXPECT_EQ(result.path.size(), 61u);  // one point per cell: max(dx, dy) + 1
  // The octile heuristic is exact here: hardly anything off the path is expanded.
  EXPECT_LT(result.expanded_nodes, 3u * result.path.size());

  // Exact (off-centre) end points are kept.
  const Eigen::Vector2d off_start = start + Eigen::Vector2d(0.01, -0.02), off_goal = goal + Eigen::Vector2d(-0.02, 0.015);
  const AStarResult off = planner.plan(grid, off_start, off_goal);
  ASSERT_EQ(off.status, PlanStatus::kSuccess);
  EXPECT_EQ(off.path.front(), off_start);
  EXPECT_EQ(off.path.back(), off_goal);

  // Same cell: just the two points.
  const AStarResult same = planner.plan(grid, start, start + Eigen::Vector2d(0.01, 0.01));
  ASSERT_EQ(same.status, PlanStatus::kSuccess);
  EXPECT_EQ(same.path.size(), 2u);
}

TEST(AStarPlanner, WallWithGapGoesThroughTheGap) {
  Grid2D grid = freeGrid(100, 100);
  for (int y = 0; y < 100; ++y)
    if (y < 80 || y > 82) grid.at(Eigen::Vector2i(50, y)) = Grid2D::kOccupied;
  AStarPlanner planner(defaultConfig());
  const AStarResult result = planner.plan(grid, center(grid, 20, 10), center(grid, 80, 10));
  ASSERT_EQ(result.status, PlanStatus::kSuccess);
  EXPECT_TRUE(pathIsFree(grid, CellTraversability{}, result.path));
  bool through_gap = false;
  for (const Eigen::Vector2d& p : result.path) {
    const Eigen::Vector2i c = grid.cellOf(p);
    if (c.x() == 50) {
      EXPECT_GE(c.y(), 80);
      EXPECT_LE(c.y(), 82);
      through_gap = true;
    }
  }
  EXPECT_TRUE(through_gap);
  EXPECT_NEAR(result.cost, dijkstraCost(grid, {20, 10}, {80, 10}), 1e-3);
}

TEST(AStarPlanner, InvalidQueriesGiveTheirStatus) {
  Grid2D grid = freeGrid(60, 60);
  grid.at(Eigen::Vector2i(30, 30)) = Grid2D::kOccupied;
  // A closed ring around (10, 50).
  for (int d = -3; d <= 3; ++d) {
    grid.at(Eigen::Vector2i(10 + d, 47)) = grid.at(Eigen::Vector2i(10 + d, 53)) = Grid2D::kOccupied;
    grid.at(Eigen::Vector2i(7, 50 + d)) = grid.at(Eigen::Vector2i(13, 50 + d)) = Grid2D::kOccupied;
  }
  AStarPlanner planner(defaultConfig());
  const Eigen::Vector2d start = center(grid, 5, 5);
  EXPECT_EQ(planner.plan(grid, start, center(grid, 30, 30)).status, PlanStatus::kGoalInObstacle);
  EXPECT_EQ(planner.plan(grid, start, Eigen::Vector2d(100.0, 0.0)).status, PlanStatus::kGoalInvalid);
  EXPECT_EQ(planner.plan(grid, start, Eigen::Vector2d(std::nan(""), 0.0)).status, PlanStatus::kGoalInvalid);
  EXPECT_EQ(planner.plan(grid, center(grid, 30, 30), start).status, PlanStatus::kStartInvalid);
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(-5.0, 0.0), start).status, PlanStatus::kStartInvalid);
  const AStarResult enclosed = planner.plan(grid, start, center(grid, 10, 50));
  EXPECT_EQ(enclosed.status, PlanStatus::kNoPath);
  EXPECT_TRUE(enclosed.path.empty());
  EXPECT_GT(enclosed.expanded_nodes, 3000u);  // it searched everything reachable first
  // And the planner is still fine afterwards (scratch state reused).
  EXPECT_EQ(planner.plan(grid, start, center(grid, 50, 50)).status, PlanStatus::kSuccess);
}

TEST(AStarPlanner, NoCornerCutting) {
  // Two obstacle cells touching at a corner; start and goal on the other diagonal.
  Grid2D grid = freeGrid(12, 12);
  grid.at(Eigen::Vector2i(5, 5)) = Grid2D::kOccupied;
  grid.at(Eigen::Vector2i(6, 6)) = Grid2D::kOccupied;
  AStarPlanner planner(defaultConfig());
  const AStarResult result = planner.plan(grid, center(grid, 5, 6), center(grid, 6, 5));
  ASSERT_EQ(result.status, PlanStatus::kSuccess);
  EXPECT_GT(result.cost, kSqrt2 + 1.0);  // it has to go round
  for (size_t i = 1; i < result.path.size(); ++i) {
    const Eigen::Vector2i a = grid.cellOf(result.path[i - 1]), b = grid.cellOf(result.path[i]);
    const Eigen::Vector2i d = b - a;
    ASSERT_LE(d.cwiseAbs().maxCoeff(), 1);
    if (d.x() != 0 && d.y() != 0) {
      EXPECT_EQ(grid.at(Eigen::Vector2i(a.x() + d.x(), a.y())), Grid2D::kFree);
      EXPECT_EQ(grid.at(Eigen::Vector2i(a.x(), a.y() + d.y())), Grid2D::kFree);
    }
  }
  EXPECT_TRUE(pathIsFree(grid, CellTraversability{}, result.path));

  // A diagonal step next to a single obstacle is cut neither.
  Grid2D one = freeGrid(12, 12);
  one.at(Eigen::Vector2i(6, 5)) = Grid2D::kOccupied;
  const AStarResult beside = planner.plan(one, center(one, 5, 5), center(one, 6, 6));
  ASSERT_EQ(beside.status, PlanStatus::kSuccess);
  EXPECT_NEAR(beside.cost, 2.0, 1e-6);

  AStarConfig cutting = defaultConfig();
  cutting.allow_diagonal_corner_cutting = true;
  AStarPlanner cutter(cutting);
  const AStarResult cut = cutter.plan(grid, center(grid, 5, 6), center(grid, 6, 5));
  ASSERT_EQ(cut.status, PlanStatus::kSuccess);
  EXPECT_NEAR(cut.cost, kSqrt2, 1e-6);
}

TEST(AStarPlanner, UnknownCellsFollowTheConfig) {
  Grid2D grid = freeGrid(40, 40);
  for (int y = 0; y < 40; ++y) grid.at(Eigen::Vector2i(20, y)) = Grid2D::kUnknown;
  const Eigen::Vector2d start = center(grid, 5, 20), goal = center(grid, 35, 20);
  AStarPlanner through(defaultConfig());
  const AStarResult free_result = through.plan(grid, start, goal);
  ASSERT_EQ(free_result.status, PlanStatus::kSuccess);
  EXPECT_NEAR(free_result.cost, 30.0, 1e-4);

  AStarConfig blocked = defaultConfig();
  blocked.traversability.unknown_is_free = false;
  EXPECT_EQ(AStarPlanner(blocked).plan(grid, start, goal).status, PlanStatus::kNoPath);

  AStarConfig expensive = defaultConfig();
  expensive.unknown_cost_factor = 3.0;
  const AStarResult costly = AStarPlanner(expensive).plan(grid, start, goal);
  ASSERT_EQ(costly.status, PlanStatus::kSuccess);
  EXPECT_NEAR(costly.cost, 32.0, 1e-4);  // one unknown cell crossed at three times the price

  AStarConfig bad = defaultConfig();
  bad.unknown_cost_factor = 0.5;
  EXPECT_TRUE(test::throwsMentioning<std::invalid_argument>([&] { AStarPlanner planner(bad); }, {"unknown_cost_factor"}));
  bad = defaultConfig();
  bad.traversability.occupied_threshold = 0;
  EXPECT_THROW(AStarPlanner{bad}, std::invalid_argument);
}

TEST(AStarPlanner, OptimalOnRandomGrids) {
  std::mt19937 rng(11);
  AStarPlanner planner(defaultConfig());
  int solved = 0, unreachable = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Grid2D grid = freeGrid(50, 40);
    for (int8_t& v : grid.cells) v = (rng() % 100) < 28 ? Grid2D::kOccupied : Grid2D::kFree;
    const Eigen::Vector2i a(rng() % 50, rng() % 40), b(rng() % 50, rng() % 40);
    grid.at(a) = grid.at(b) = Grid2D::kFree;
    const AStarResult result = planner.plan(grid, grid.cellCenter(a), grid.cellCenter(b));
    const double reference = dijkstraCost(grid, a, b);
    if (std::isinf(reference)) {
      EXPECT_EQ(result.status, PlanStatus::kNoPath);
      ++unreachable;
      continue;
    }
    ASSERT_EQ(result.status, PlanStatus::kSuccess) << trial;
    EXPECT_NEAR(result.cost, reference, 1e-3 * (1.0 + reference)) << trial;
    EXPECT_NEAR(pathLength(result.path), reference * kRes, 1e-3) << trial;
    EXPECT_TRUE(pathIsFree(grid, CellTraversability{}, result.path)) << trial;
    ++solved;
  }
  EXPECT_GT(solved, 20);
  EXPECT_GT(unreachable, 0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
