#pragma once
// Outcome of a path query, shared by the grid planners.
#include <Eigen/Core>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/cell_traversability.hpp"

namespace wheelchair_nav {

enum class PlanStatus {
  kSuccess,
  kStartInvalid,    ///< start off the map or on a blocked cell (the chair is "in" an obstacle)
  kGoalInvalid,     ///< goal off the map
  kGoalInObstacle,  ///< goal on a blocked cell
  kNoPath,          ///< both valid, but no free connection (or none found in time)
};

inline const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kStartInvalid: return "start_invalid";
    case PlanStatus::kGoalInvalid: return "goal_invalid";
    case PlanStatus::kGoalInObstacle: return "goal_in_obstacle";
    case PlanStatus::kNoPath: return "no_path";
  }
  return "unknown";
}

/// Whether a query can be planned at all, checked the same way by every grid planner:
/// kSuccess when start and goal are finite, the start on a free cell and the goal on the map
/// and free; else the first of kStartInvalid, kGoalInvalid, kGoalInObstacle that applies.
inline PlanStatus endpointStatus(const Grid2D& grid, const CellTraversability& rule, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal) {
  if (!start.allFinite() || !rule.isFree(grid, start)) return PlanStatus::kStartInvalid;
  if (!goal.allFinite() || !grid.contains(goal)) return PlanStatus::kGoalInvalid;
  if (!rule.isFree(grid, goal)) return PlanStatus::kGoalInObstacle;
  return PlanStatus::kSuccess;
}

}  // namespace wheelchair_nav
