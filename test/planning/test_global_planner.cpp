// GlobalPlanner::blocked: what is left of a path for a chair on it, the leg from the chair to
// the next waypoint included.
#include <gtest/gtest.h>

#include "wheelchair_nav/planning/global_planner.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"

namespace wheelchair_nav {
namespace {

Grid2D freeGrid() { return Grid2D(100, 100, 0.05, Eigen::Vector2d(-2.5, -2.5), Grid2D::kFree); }

void occupy(Grid2D& g, const Eigen::Vector2d& at) {
  const Eigen::Vector2i c = ((at - g.origin) / g.resolution).array().floor().cast<int>();
  g.cells[static_cast<size_t>(c.y() * g.width + c.x())] = Grid2D::kOccupied;
}

const std::vector<Eigen::Vector2d> kPath{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};

TEST(GlobalPlannerBlocked, AFreePathIsNotBlocked) {
  const GlobalPlanner planner{PathPlannerNodeConfig()};
  EXPECT_FALSE(planner.blocked(freeGrid(), kPath, Eigen::Vector2d(0.3, 0.02)));
}

TEST(GlobalPlannerBlocked, AnObstacleOnTheRestIsBlocked) {
  const GlobalPlanner planner{PathPlannerNodeConfig()};
  Grid2D g = freeGrid();
  occupy(g, Eigen::Vector2d(1.0, 0.5));
  EXPECT_TRUE(planner.blocked(g, kPath, Eigen::Vector2d(0.3, 0.02)));
}

// The chair off its path (0.2 m beside the first leg, nearest to the waypoint (0, 0)) with an
// obstacle between it and the waypoint it heads for: blocked, though the path itself is free.
TEST(GlobalPlannerBlocked, AnObstacleOnTheLegToTheNextWaypointIsBlocked) {
  const GlobalPlanner planner{PathPlannerNodeConfig()};
  Grid2D g = freeGrid();
  occupy(g, Eigen::Vector2d(0.6, 0.12));
  EXPECT_FALSE(pathIsFree(g, CellTraversability{}, {{0.4, 0.2}, {1.0, 0.0}}));
  EXPECT_TRUE(pathIsFree(g, CellTraversability{}, kPath));
  EXPECT_TRUE(planner.blocked(g, kPath, Eigen::Vector2d(0.4, 0.2)));
}

// A chair past the end of its path: the leg back to the last waypoint is what is left.
TEST(GlobalPlannerBlocked, PastTheEndTheLegToTheLastWaypointCounts) {
  const GlobalPlanner planner{PathPlannerNodeConfig()};
  Grid2D g = freeGrid();
  occupy(g, Eigen::Vector2d(1.0, 1.2));
  EXPECT_TRUE(planner.blocked(g, kPath, Eigen::Vector2d(1.0, 1.4)));
  EXPECT_FALSE(planner.blocked(freeGrid(), kPath, Eigen::Vector2d(1.0, 1.4)));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
