#pragma once
// Whether the pose the controller closes its loop on jumped between two control ticks: moved
// farther than the chair's limits allow in the time between the poses' stamps (an odometry
// reset to the origin, map -> base_link after initialpose), or whether a transform that should
// only creep (the one its waypoints were converted with, e.g. map -> odom) moved at once.
// Waypoints converted before such a jump lead somewhere else: the controller stops.
#include <optional>
#include <string>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// ControllerState.reason when the controller stopped on a jump (the planner replans on it).
inline constexpr const char* kPoseJumpedReason = "pose jumped";

struct PoseJumpConfig {
  double jump_distance = 0.10;  ///< m beyond what the velocity limit allows between two poses
  double jump_angle = 0.10;     ///< rad beyond what the angular velocity limit allows
  /// "" when valid, else "name: why".
  std::string validate() const;
};

class PoseJumpDetector {
 public:
  /// `max_linear_velocity`, `max_angular_velocity`: the chair's limits. Throws
  /// std::invalid_argument on an invalid config or a limit that is not finite and > 0.
  PoseJumpDetector(const PoseJumpConfig& config, double max_linear_velocity, double max_angular_velocity);

  /// The pose at stamp `t` [s]: "" or why it jumped from the previous one (then it is the
  /// new reference). The first pose after forget() never jumps.
  std::string observe(const Pose2D& pose, double t);
  /// The transform the waypoints were converted with, now: "" or why it moved from the
  /// previous one at once (it is then the new reference).
  std::string observeTransform(const Pose2D& transform);
  /// No previous pose or transform (a new path, a stop).
  void forget();
  void forgetTransform() { transform_.reset(); }

 private:
  std::string beyond(const Pose2D& from, const Pose2D& to, double allowed_distance, double allowed_angle,
                     const char* what) const;

  PoseJumpConfig config_;
  double max_linear_velocity_, max_angular_velocity_;
  std::optional<Pose2D> pose_, transform_;
  double pose_t_ = 0.0;
};

}  // namespace wheelchair_nav
