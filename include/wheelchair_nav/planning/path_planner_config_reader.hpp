#pragma once
// The path planner's parameter names (config/path_planner.yaml), shared by the nodelet and
// the offline tools.
#include <limits>
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"
#include "wheelchair_nav/planning/path_smoother.hpp"

namespace wheelchair_nav {

/// The path planner nodelet's settings: A*'s, the smoother's, the move_base action's, its own.
struct PathPlannerNodeConfig {
  // What the chair runs, where it differs from the planners' library defaults.
  PathPlannerNodeConfig() {
    astar.unknown_cost_factor = 1.5;  // unseen cells cost more: seen free space is preferred
    smoother.waypoint_spacing = 0.5;  // m: the controller's waypoints at most this far apart
  }
  AStarConfig astar;
  PathSmootherConfig smoother;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double tf_timeout = 0.2;  // s to wait for the chair's pose and a goal's frame
  NavigationGoalConfig goal;  // the move_base action's tolerance and timeouts
  std::string action_name = "move_base";
  double feedback_rate = 5.0;  // Hz: the action's feedback and its timeouts' checks
  double off_map_margin = 1.0;  // m of unknown cells around an off-map start, goal or path point
  int max_grid_cells = 4000000;  // the grid grown for an off-map goal stays within this
  // A goal given in another frame than map_frame, placed there again this far (m, rad) from
  // where its path was planned to (initialpose moved map -> odom): the chair stops and replans.
  double goal_jump_distance = 0.10;
  double goal_jump_angle = 0.10;
};

/// `Params` as for readIcpConfig().
template <typename Params>
PathPlannerNodeConfig readPathPlannerNodeConfig(const Params& p) {
  PathPlannerNodeConfig c;
  CellTraversability t;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, t, occupied_threshold, unknown_is_free);
  c.astar.traversability = c.smoother.traversability = t;
  c.astar.unknown_cost_factor = p.get("unknown_cost_factor", c.astar.unknown_cost_factor);
  p.require(c.astar.validate());
  c.smoother.bspline = p.get("bspline", c.smoother.bspline);
  c.smoother.waypoint_spacing = p.nonNegative("waypoint_spacing", c.smoother.waypoint_spacing);
  p.require(c.smoother.validate());
  p.uniqueFrames({{"map_frame", c.map_frame}, {"base_frame", c.base_frame}});
  c.tf_timeout = p.tfWait("tf_timeout", c.tf_timeout);
  NavigationGoalConfig& g = c.goal;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, g, goal_tolerance, controller_timeout, stopped_timeout, pose_timeout);
  p.require(g.validate());
  c.action_name = p.nonEmpty("action_name", c.action_name);
  c.feedback_rate = p.positive("feedback_rate", c.feedback_rate);
  c.off_map_margin = p.nonNegative("off_map_margin", c.off_map_margin);
  c.max_grid_cells = p.intInRange("max_grid_cells", c.max_grid_cells, 1, std::numeric_limits<int>::max());
  c.goal_jump_distance = p.positive("goal_jump_distance", c.goal_jump_distance);
  c.goal_jump_angle = p.positive("goal_jump_angle", c.goal_jump_angle);
  return c;
}

}  // namespace wheelchair_nav
