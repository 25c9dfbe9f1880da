#pragma once
// The planner nodelet's planning (paper V-C): A* on the inflated grid, then the smoother, on the
// map or, with unknown_is_free, the map grown by unknown cells to reach the points (a goal
// beyond a growing or rolling map); and whether new obstacles cut what is left of a path.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/planning/path_planner_config_reader.hpp"
#include "wheelchair_nav/planning/path_smoother.hpp"

namespace wheelchair_nav {

/// One plan: its outcome and, on success, the smoothed waypoints (map frame).
struct PlanOutcome {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> waypoints;
  double length_m = 0.0, ms = 0.0;
  std::string detail;
  bool succeeded() const { return status == PlanStatus::kSuccess; }
  /// planner/status's line: "failed: <why>", or "<what>: N waypoints, L m, T ms" on success.
  std::string statusLine(const std::string& what) const;
};

/// The planner's status lines (planner/status): the last one, and how many plans, replans and
/// failures were reported, by the line's first word.
struct PlannerStatusLog {
  std::string last;
  size_t plans = 0, replans = 0, failures = 0;
  void add(const std::string& status) {
    last = status;
    if (failed()) ++failures;
    else if (status.rfind("replanned", 0) == 0) ++replans;
    else if (status.rfind("planned", 0) == 0) ++plans;
  }
  bool failed() const { return last.rfind("failed", 0) == 0; }
};

class GlobalPlanner {
 public:
  /// Throws std::invalid_argument on an invalid A* or smoother configuration.
  explicit GlobalPlanner(const PathPlannerNodeConfig& config);

  /// From start to goal on `map` (nullptr: no map yet, a failure saying so); ms is the time taken.
  PlanOutcome plan(const Grid2D* map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  /// Whether an obstacle on `map` cuts what is left of `path` for a chair at `here`: the leg
  /// from `here` to the end of the path's leg nearest to it, and the path from there on.
  bool blocked(const Grid2D& map, const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& here) const;

 private:
  Grid2D planningGrid(const Grid2D& map, const std::vector<Eigen::Vector2d>& points) const;

  PathPlannerNodeConfig config_;
  AStarPlanner astar_;
  PathSmoother smoother_;
};

}  // namespace wheelchair_nav
