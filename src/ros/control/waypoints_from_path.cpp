#include "wheelchair_nav/ros/control/waypoints_from_path.hpp"

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
std::string quaternionText(const geometry_msgs::Quaternion& q) {
  std::ostringstream text;
  text << "(" << q.x << ", " << q.y << ", " << q.z << ", " << q.w << ")";
  return text.str();
}
}  // namespace

std::vector<Waypoint> waypointsInFrame(const nav_msgs::Path& path, const std::string& pose_frame,
                                       const tf2_ros::Buffer& buffer, double transform_timeout) {
  const std::string frame = path.header.frame_id.empty() ? pose_frame : path.header.frame_id;
  geometry_msgs::TransformStamped to_pose_frame;
  if (frame != pose_frame)
    to_pose_frame = buffer.lookupTransform(pose_frame, frame, ros::Time(0), ros::Duration(transform_timeout));
  std::vector<Waypoint> waypoints;
  for (const auto& stamped : path.poses) {
    geometry_msgs::Pose pose = stamped.pose;
    if (frame != pose_frame) tf2::doTransform(stamped.pose, pose, to_pose_frame);
    Waypoint wp{pose.position.x, pose.position.y, std::nullopt};
    if (!std::isfinite(wp.x) || !std::isfinite(wp.y)) {
      std::ostringstream why;
      why << "waypoint " << waypoints.size() << " is not finite (" << wp.x << ", " << wp.y << ")";
      throw std::runtime_error(why.str());
    }
    waypoints.push_back(wp);
  }
  if (path.poses.empty()) return waypoints;
  const auto& q = path.poses.back().pose.orientation;
  if (q.x != 0 || q.y != 0 || q.z != 0 || q.w != 0) {  // an all-zero quaternion means "any heading"
    // A NaN heading would be a turn at full speed that never ends: refused, with the reason.
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
      throw std::runtime_error("the goal orientation is not finite " + quaternionText(q));
    if (std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w) < 1e-6)
      throw std::runtime_error("the goal orientation " + quaternionText(q) + " cannot be normalised");
    geometry_msgs::Pose last = path.poses.back().pose;
    tf2::Quaternion normalised;
    tf2::fromMsg(q, normalised);
    last.orientation = tf2::toMsg(normalised.normalized());
    if (frame != pose_frame) tf2::doTransform(last, last, to_pose_frame);
    const double yaw = tf2::getYaw(last.orientation);
    if (!std::isfinite(yaw)) throw std::runtime_error("the goal heading is not finite " + quaternionText(q));
    waypoints.back().yaw = yaw;
  }
  return waypoints;
}

}  // namespace wheelchair_nav
