#include "wheelchair_nav/planning/global_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "wheelchair_nav/mapping/grid_reframe.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"

namespace wheelchair_nav {

std::string PlanOutcome::statusLine(const std::string& what) const {
  if (!succeeded()) return std::string("failed: ") + (detail.empty() ? toString(status) : detail);
  char line[160];
  std::snprintf(line, sizeof line, "%s: %zu waypoints, %.2f m, %.1f ms", what.c_str(), waypoints.size(), length_m, ms);
  return line;
}

GlobalPlanner::GlobalPlanner(const PathPlannerNodeConfig& config)
    : config_(config), astar_(config.astar), smoother_(config.smoother) {}

Grid2D GlobalPlanner::planningGrid(const Grid2D& map, const std::vector<Eigen::Vector2d>& points) const {
  if (!config_.astar.traversability.unknown_is_free) return map;
  return coveringPoints(map, points, config_.off_map_margin, config_.max_grid_cells);
}

PlanOutcome GlobalPlanner::plan(const Grid2D* map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  PlanOutcome out;
  if (!map) {
    out.detail = "no obstacle map yet";
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Grid2D grid = planningGrid(*map, {start, goal});
  const AStarResult a = astar_.plan(grid, start, goal);
  out.status = a.status;
  if (a.status == PlanStatus::kSuccess) {
    const SmoothedPath s = smoother_.smooth(grid, a.path);
    out.waypoints = s.waypoints;
    out.length_m = s.length;
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

bool GlobalPlanner::blocked(const Grid2D& map, const std::vector<Eigen::Vector2d>& path,
                            const Eigen::Vector2d& here) const {
  if (path.empty()) return false;
  // The chair is on (or near) the leg nearest to it and heads for that leg's end: what is left
  // to drive is the leg from the chair to it, then the rest of the path.
  size_t next = 0;
  double nearest = (path[0] - here).norm();
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d leg = path[i] - path[i - 1];
    const double along = leg.squaredNorm() > 0.0 ? std::clamp((here - path[i - 1]).dot(leg) / leg.squaredNorm(), 0.0, 1.0) : 1.0;
    const double distance = (path[i - 1] + along * leg - here).norm();
    if (distance < nearest) nearest = distance, next = i;
  }
  std::vector<Eigen::Vector2d> rest{here};
  rest.insert(rest.end(), path.begin() + static_cast<long>(next), path.end());
  return !pathIsFree(planningGrid(map, rest), config_.astar.traversability, rest);
}

}  // namespace wheelchair_nav
