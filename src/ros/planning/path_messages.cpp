#include "wheelchair_nav/ros/planning/path_messages.hpp"

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

#include "wheelchair_nav/planning/path_headings.hpp"

namespace wheelchair_nav {

geometry_msgs::PoseStamped planarPose(const Eigen::Vector2d& xy, double yaw, const std::string& frame, const ros::Time& stamp) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.header.stamp = stamp;
  p.pose.position.x = xy.x();
  p.pose.position.y = xy.y();
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  p.pose.orientation = tf2::toMsg(q);
  return p;
}

std::optional<StampedPlanarPose> latestPlanarPose(const tf2_ros::Buffer& tf, const std::string& frame,
                                                  const std::string& child, double wait, std::string* why) {
  try {
    const auto t = tf.lookupTransform(frame, child, ros::Time(0), ros::Duration(wait));
    return StampedPlanarPose{Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y),
                             tf2::getYaw(t.transform.rotation), t.header.stamp};
  } catch (const tf2::TransformException& e) {
    *why = e.what();
    return std::nullopt;
  }
}

void reportPlanner(diagnostic_updater::DiagnosticStatusWrapper& s, const PlannerStatusLog& status, bool has_map,
                   bool goal_active, bool action_goal_active, double map_age_s) {
  using diagnostic_msgs::DiagnosticStatus;
  if (!has_map) s.summary(DiagnosticStatus::WARN, "no obstacle map yet: goals cannot be planned");
  else if (status.failed()) s.summary(DiagnosticStatus::WARN, status.last);
  else s.summary(DiagnosticStatus::OK, status.last.empty() ? "waiting for a goal" : status.last);
  s.add("last status", status.last);
  s.add("goal active", goal_active);
  s.add("action goal active", action_goal_active);
  s.add("plans", status.plans);
  s.add("replans", status.replans);
  s.add("failures", status.failures);
  s.add("obstacle map age [s]", map_age_s);
}

nav_msgs::Path toPathMsg(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                         const ros::Time& stamp, const std::string& frame) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  const std::vector<double> yaws = pathHeadings(waypoints, final_yaw, start_yaw);
  for (size_t i = 0; i < waypoints.size(); ++i) path.poses.push_back(planarPose(waypoints[i], yaws[i], frame, stamp));
  return path;
}

nav_msgs::Path forController(nav_msgs::Path path, double final_yaw) {
  if (!path.poses.empty() && !std::isfinite(final_yaw)) path.poses.back().pose.orientation = geometry_msgs::Quaternion();
  return path;
}

std::optional<Eigen::Vector3d> goalInFrame(const tf2_ros::Buffer& tf, const geometry_msgs::PoseStamped& goal,
                                           const std::string& map_frame, double timeout, std::string* why) {
  const auto& q = goal.pose.orientation;
  const bool no_heading = q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0;
  geometry_msgs::PoseStamped in_map = goal;
  if (no_heading) in_map.pose.orientation.w = 1.0;  // a rotation tf can apply; the heading is dropped below
  if (!goal.header.frame_id.empty() && goal.header.frame_id != map_frame) {
    try {
      in_map = tf.transform(in_map, map_frame, ros::Duration(timeout));
    } catch (const tf2::TransformException& e) {
      *why = "goal in frame '" + goal.header.frame_id + "' cannot be placed in " + map_frame + ": " + e.what();
      return std::nullopt;
    }
  }
  const auto& p = in_map.pose;
  const double yaw = no_heading ? NAN : tf2::getYaw(p.orientation);
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || (!no_heading && !std::isfinite(yaw))) {
    *why = "goal position or orientation is not finite";
    return std::nullopt;
  }
  return Eigen::Vector3d(p.position.x, p.position.y, yaw);
}

}  // namespace wheelchair_nav
