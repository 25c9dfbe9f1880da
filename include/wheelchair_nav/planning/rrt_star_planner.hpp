#pragma once
// OMPL's RRT* on the same inflated grid, the sampling-based yardstick for A* + smoothing in
// bench_plan (it is anytime: it refines its path until the time limit).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/grid_motion_check.hpp"
#include "wheelchair_nav/planning/plan_status.hpp"

namespace wheelchair_nav {

struct RrtStarConfig {
  CellTraversability traversability;
  double time_limit = 0.2;  ///< s of planning; RRT* uses all of it to shorten its path
  double range = 0.0;       ///< m, longest tree edge; 0: OMPL's default (a fifth of the grid's diagonal)
  double goal_bias = 0.05;  ///< fraction of samples drawn at the goal
  GridMotionCheck motion_check = GridMotionCheck::kExact;  ///< as PathSmootherConfig
  double motion_resolution_cells = 0.5;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

struct RrtStarResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> path;  ///< start ... goal, the tree's best path; empty unless kSuccess
  double solve_time = 0.0;            ///< s spent in OMPL's solve()
  double first_solution_time = -1.0;  ///< s into solve() when a first path was known; < 0: none
};

class RrtStarPlanner {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit RrtStarPlanner(RrtStarConfig config);

  RrtStarResult plan(const Grid2D& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;

  const RrtStarConfig& config() const { return config_; }

 private:
  RrtStarConfig config_;
};

}  // namespace wheelchair_nav
