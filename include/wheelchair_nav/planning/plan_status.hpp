#pragma once
// Outcome of a path query, shared by the grid planners.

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

}  // namespace wheelchair_nav
