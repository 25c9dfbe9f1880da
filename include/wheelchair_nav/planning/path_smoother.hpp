#pragma once
// Turns A*'s staircase of cell centres into few, straight-ish legs for the rotate-translate
// controller (paper V-C: "A-star ... combined with a path smoother"): OMPL's shortcutting,
// then B-spline smoothing, each result kept only if every segment passes the exact grid
// check (segmentIsFree: every touched cell free), else the previous stage's result.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/grid_motion_check.hpp"

namespace wheelchair_nav {

struct PathSmootherConfig {
  CellTraversability traversability;  ///< must match the planner's
  /// How OMPL checks shortcuts: exactly (the final check's rule, default) or sampled every
  /// motion_resolution_cells.
  GridMotionCheck motion_check = GridMotionCheck::kExact;
  double motion_resolution_cells = 0.5;
  bool bspline = true;             ///< smoothBSpline after shortcutting
  unsigned int bspline_steps = 5;  ///< smoothBSpline's maxSteps
  /// > 0 [m]: the waypoints are re-spaced for the waypoint controller: vertices are dropped
  /// while the path between kept ones stays within this length and their chord collision-
  /// free (B-splines leave a vertex every few cm), then legs still longer are cut into equal
  /// parts, so that no two consecutive waypoints are farther apart. 0 keeps every vertex.
  double waypoint_spacing = 0.0;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

struct SmoothedPath {
  enum class Stage {
    kBSpline,   ///< shortcut + B-spline result
    kShortcut,  ///< the B-spline result collided (or was off or longer), the shortcut one did not
    kInput,     ///< nothing better was collision-free, the input collides, or it has < 3 points
  };
  std::vector<Eigen::Vector2d> waypoints;  ///< from the input's first point to its last
  Stage stage = Stage::kInput;
  bool input_free = false;  ///< whether the input path passed the grid check
  double input_length = 0.0;
  double length = 0.0;
};
const char* toString(SmoothedPath::Stage stage);

class PathSmoother {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit PathSmoother(PathSmootherConfig config);

  /// Smooths `path` (world coordinates, e.g. AStarResult::path) on `grid` (the inflated one
  /// the path was planned on). The end points are kept exactly. Randomised (OMPL's
  /// shortcutting samples): the result varies between calls, never its validity.
  SmoothedPath smooth(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path) const;

  const PathSmootherConfig& config() const { return config_; }

 private:
  /// OMPL stages on result.waypoints (>= 3 points, free); sets waypoints and stage.
  void shortenAndSmooth(const Grid2D& grid, SmoothedPath& result) const;
  std::vector<Eigen::Vector2d> thinned(const Grid2D& grid, const std::vector<Eigen::Vector2d>& path) const;

  PathSmootherConfig config_;
};

}  // namespace wheelchair_nav
