#pragma once
// A goal as it was given (its frame) and where the planner placed it in its own frame for the
// path being driven. A goal in another frame (a move_base goal in map, the planner on odom)
// moves when tf moves that frame (initialpose resets map -> odom): placed again, it tells how
// far, so the planner can stop the chair and plan to where the goal now is.
#include <geometry_msgs/PoseStamped.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Core>
#include <optional>
#include <string>

namespace wheelchair_nav {

class PlacedGoal {
 public:
  /// `placed`: x, y, yaw (NaN: any heading) in the planner's frame, as goalInFrame gives.
  PlacedGoal(const geometry_msgs::PoseStamped& given, const Eigen::Vector3d& placed) : given_(given), placed_(placed) {}

  const Eigen::Vector3d& placed() const { return placed_; }
  /// The goal placed in `map_frame` by tf's latest transform; nothing when its frame is
  /// map_frame (it cannot move) or tf cannot place it now.
  std::optional<Eigen::Vector3d> placeAgain(const tf2_ros::Buffer& tf, const std::string& map_frame) const;
  /// `again` is more than `distance` m or `angle` rad from placed().
  bool movedBeyond(const Eigen::Vector3d& again, double distance, double angle) const;
  void setPlaced(const Eigen::Vector3d& placed) { placed_ = placed; }

 private:
  geometry_msgs::PoseStamped given_;
  Eigen::Vector3d placed_;
};

}  // namespace wheelchair_nav
