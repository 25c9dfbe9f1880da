#pragma once
// Whether the pose the controller closes its loop on jumped between two control ticks: moved
// farther than the chair's limits allow in the time between the poses' stamps (an odometry
// reset to the origin, map -> base_link after initialpose), or whether a transform that should
// only creep (the one its waypoints were converted with, e.g. map -> odom) moved at once.
// Waypoints converted before such a jump lead somewhere else: the controller stops.
// Across a pose outage the time between the stamps is no licence to move: the controller stopped
// commanding at pose_timeout, so the chair covered at most the limit's speed for pose_timeout
// plus its braking time (max velocity / max acceleration); the allowed motion is capped there.
// Time going back (a bag loop, a simulator restart) allows that much too.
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

/// The chair's limits and how long the controller commands without a fresh pose.
struct PoseJumpLimits {
  double max_linear_velocity = 0.0;       ///< m/s
  double max_angular_velocity = 0.0;      ///< rad/s
  double max_linear_acceleration = 0.0;   ///< m/s^2
  double max_angular_acceleration = 0.0;  ///< rad/s^2
  double pose_timeout = 0.0;              ///< s: an older pose stops the controller
};

class PoseJumpDetector {
 public:
  /// Throws std::invalid_argument on an invalid config or a limit that is not finite and > 0.
  PoseJumpDetector(const PoseJumpConfig& config, const PoseJumpLimits& limits);

  /// The pose at stamp `t` [s]: "" or why it jumped from the previous one (then it is the
  /// new reference). The first pose after forget() never jumps.
  std::string observe(const Pose2D& pose, double t);
  /// How far [s] the last observe()'s stamp went back from the previous one (beyond a small
  /// tolerance), else 0: for the caller's warning.
  double timeWentBack() const { return went_back_; }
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
  PoseJumpLimits limits_;
  double linear_blind_, angular_blind_;  // s: the longest the chair moves unseen
  std::optional<Pose2D> pose_, transform_;
  double pose_t_ = 0.0;
  double went_back_ = 0.0;
};

}  // namespace wheelchair_nav
