#include "wheelchair_nav/planning/path_smoother.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "wheelchair_nav/common/validated.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"
#include "wheelchair_nav/planning/grid_state_validity_checker.hpp"

namespace wheelchair_nav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

og::PathGeometric toOmpl(const ob::SpaceInformationPtr& si, const std::vector<Eigen::Vector2d>& points) {
  og::PathGeometric path(si);
  ob::State* state = si->allocState();
  for (const Eigen::Vector2d& p : points) {
    auto* xy = state->as<ob::RealVectorStateSpace::StateType>();
    xy->values[0] = p.x();
    xy->values[1] = p.y();
    path.append(state);  // copies the state
  }
  si->freeState(state);
  return path;
}

std::vector<Eigen::Vector2d> fromOmpl(const og::PathGeometric& path) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* xy = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    points.emplace_back(xy->values[0], xy->values[1]);
  }
  return points;
}

}  // namespace

const char* toString(SmoothedPath::Stage stage) {
  switch (stage) {
    case SmoothedPath::Stage::kBSpline: return "bspline";
    case SmoothedPath::Stage::kShortcut: return "shortcut";
    case SmoothedPath::Stage::kInput: return "input";
  }
  return "unknown";
}

std::string PathSmootherConfig::validate() const {
  const std::string rule = traversability.validate();
  if (!rule.empty()) return "traversability." + rule;
  std::ostringstream why;
  if (!(motion_resolution_cells > 0.0 && motion_resolution_cells <= 10.0))
    why << "motion_resolution_cells: must be in (0, 10], got " << motion_resolution_cells;
  else if (bspline_steps > 100) why << "bspline_steps: must be <= 100, got " << bspline_steps;
  else if (!(waypoint_spacing >= 0.0 && std::isfinite(waypoint_spacing)))
    why << "waypoint_spacing: must be >= 0 and finite, got " << waypoint_spacing;
  return why.str();
}

PathSmoother::PathSmoother(PathSmootherConfig config) : config_(validated(config, "PathSmootherConfig")) {}

SmoothedPath PathSmoother::smooth(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path) const {
  SmoothedPath result;
  result.waypoints = path;
  result.input_length = result.length = pathLength(path);
  const CellTraversability& rule = config_.traversability;
  result.input_free = pathIsFree(grid, rule, path);
  if (!result.input_free) return result;  // nothing safe to start from
  if (path.size() >= 3) shortenAndSmooth(grid, result);
  if (config_.waypoint_spacing > 0.0) result.waypoints = thinned(grid, result.waypoints);
  result.length = pathLength(result.waypoints);
  return result;
}

void PathSmoother::shortenAndSmooth(const Grid2D& grid, SmoothedPath& result) const {
  const CellTraversability& rule = config_.traversability;
  const ob::SpaceInformationPtr si = makeGridSpaceInformation(grid, rule, config_.motion_check, config_.motion_resolution_cells);
  og::PathSimplifier simplifier(si);
  og::PathGeometric omplPath = toOmpl(si, result.waypoints);
  simplifier.reduceVertices(omplPath);
  simplifier.shortcutPath(omplPath);
  const std::vector<Eigen::Vector2d> shortcut = fromOmpl(omplPath);
  // The grid check is the final word (OMPL's may be the sampled one).
  if (!pathIsFree(grid, rule, shortcut)) return;
  result.waypoints = shortcut;
  result.stage = SmoothedPath::Stage::kShortcut;
  if (!config_.bspline) return;
  simplifier.smoothBSpline(omplPath, config_.bspline_steps);
  std::vector<Eigen::Vector2d> spline = fromOmpl(omplPath);
  if (pathIsFree(grid, rule, spline) && pathLength(spline) <= pathLength(shortcut) + 1e-9) {
    result.waypoints = std::move(spline);
    result.stage = SmoothedPath::Stage::kBSpline;
  }
}

std::vector<Eigen::Vector2d> PathSmoother::thinned(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path) const {
  if (path.size() < 2) return path;
  std::vector<Eigen::Vector2d> kept{path.front()};
  size_t anchor = 0;
  while (anchor + 1 < path.size()) {
    // Farthest vertex within the spacing (along the path) whose chord from the anchor is free;
    // the next vertex always qualifies: its chord is a leg of the (free) path.
    size_t best = anchor + 1;
    double along = (path[anchor + 1] - path[anchor]).norm();
    for (size_t j = anchor + 2; j < path.size(); ++j) {
      along += (path[j] - path[j - 1]).norm();
      if (along > config_.waypoint_spacing) break;
      if (segmentIsFree(grid, config_.traversability, path[anchor], path[j])) best = j;
    }
    kept.push_back(path[best]);
    anchor = best;
  }
  // Cut legs longer than the spacing (straight shortcuts): points on a free leg are free.
  std::vector<Eigen::Vector2d> spaced{kept.front()};
  for (size_t i = 1; i < kept.size(); ++i) {
    const Eigen::Vector2d leg = kept[i] - kept[i - 1];
    const int parts = std::max(1, static_cast<int>(std::ceil(leg.norm() / config_.waypoint_spacing - 1e-9)));
    for (int k = 1; k < parts; ++k) spaced.push_back(kept[i - 1] + leg * (static_cast<double>(k) / parts));
    spaced.push_back(kept[i]);
  }
  return spaced;
}

}  // namespace wheelchair_nav
