#include "wheelchair_nav/ros/planning/placed_goal.hpp"

#include <cmath>

#include "wheelchair_nav/ros/planning/path_messages.hpp"

namespace wheelchair_nav {

std::optional<Eigen::Vector3d> PlacedGoal::placeAgain(const tf2_ros::Buffer& tf, const std::string& map_frame) const {
  if (given_.header.frame_id.empty() || given_.header.frame_id == map_frame) return std::nullopt;
  geometry_msgs::PoseStamped latest = given_;
  latest.header.stamp = ros::Time(0);  // where the frame is now, not where it was when given
  std::string why;
  return goalInFrame(tf, latest, map_frame, 0.0, &why);
}

bool PlacedGoal::movedBeyond(const Eigen::Vector3d& again, double distance, double angle) const {
  if ((again.head<2>() - placed_.head<2>()).norm() > distance) return true;
  if (!std::isfinite(again[2]) || !std::isfinite(placed_[2])) return false;  // any heading
  return std::abs(std::remainder(again[2] - placed_[2], 2.0 * M_PI)) > angle;
}

}  // namespace wheelchair_nav
