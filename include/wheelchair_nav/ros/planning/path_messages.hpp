#pragma once
// The planner's ROS messages: waypoints as nav_msgs/Path (the controller's interface), goals
// placed in the map frame through tf, its /diagnostics status.
#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/planning/global_planner.hpp"

namespace wheelchair_nav {

/// The planned path in `frame`: every pose faces the next one, the last the goal's heading, or
/// with a goal of any heading (final_yaw NaN) the direction it arrives in (pathHeadings);
/// never a zero quaternion.
nav_msgs::Path toPathMsg(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                         const ros::Time& stamp, const std::string& frame);

/// The controller's copy of a path: the same, but a goal of any heading keeps the waypoints
/// interface's all-zero last quaternion ("no final heading"), or the chair would turn at the
/// end to a heading nobody asked for.
nav_msgs::Path forController(nav_msgs::Path path, double final_yaw);

/// The goal in `map_frame` (x, y, yaw; yaw NaN for an all-zero quaternion: any heading), or
/// nothing, with why in *why, when its frame is unknown to tf (waiting up to `timeout` s) or
/// its values are not finite.
std::optional<Eigen::Vector3d> goalInFrame(const tf2_ros::Buffer& tf, const geometry_msgs::PoseStamped& goal,
                                           const std::string& map_frame, double timeout, std::string* why);

/// A pose in the plane at a stamp (the chair's, in the map frame).
struct StampedPlanarPose {
  Eigen::Vector2d xy;
  double yaw = 0.0;
  ros::Time stamp;
};
/// The latest `child` in `frame` from tf, waiting up to `wait` s; nothing (why in *why) without.
std::optional<StampedPlanarPose> latestPlanarPose(const tf2_ros::Buffer& tf, const std::string& frame,
                                                  const std::string& child, double wait, std::string* why);

/// The "path planner" status: WARN without a map or after a failed plan; the counts.
void reportPlanner(diagnostic_updater::DiagnosticStatusWrapper& s, const PlannerStatusLog& status, bool has_map,
                   bool goal_active, bool action_goal_active, double map_age_s);

/// A pose in the plane as a PoseStamped.
geometry_msgs::PoseStamped planarPose(const Eigen::Vector2d& xy, double yaw, const std::string& frame, const ros::Time& stamp);

}  // namespace wheelchair_nav
