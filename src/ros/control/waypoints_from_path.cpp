#include "wheelchair_nav/ros/control/waypoints_from_path.hpp"

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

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
    if (!std::isfinite(wp.x) || !std::isfinite(wp.y)) throw std::runtime_error("waypoint is not finite");
    waypoints.push_back(wp);
  }
  if (path.poses.empty()) return waypoints;
  const auto& q = path.poses.back().pose.orientation;
  if (q.x != 0 || q.y != 0 || q.z != 0 || q.w != 0) {  // an all-zero quaternion means "any heading"
    geometry_msgs::Pose last = path.poses.back().pose;
    if (frame != pose_frame) tf2::doTransform(path.poses.back().pose, last, to_pose_frame);
    waypoints.back().yaw = tf2::getYaw(last.orientation);
  }
  return waypoints;
}

}  // namespace wheelchair_nav
