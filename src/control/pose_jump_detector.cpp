#include "wheelchair_nav/control/pose_jump_detector.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
// s: a stamp this little behind the previous one is out of order, not time going back.
constexpr double kOutOfOrder = 0.05;
}  // namespace

std::string PoseJumpConfig::validate() const {
  if (!positive(jump_distance)) return "pose_jump_distance: must be finite and > 0";
  if (!positive(jump_angle)) return "pose_jump_angle: must be finite and > 0";
  return "";
}

PoseJumpDetector::PoseJumpDetector(const PoseJumpConfig& config, const PoseJumpLimits& limits)
    : config_(config), limits_(limits) {
  if (const std::string problem = config_.validate(); !problem.empty()) throw std::invalid_argument(problem);
  const PoseJumpLimits& l = limits;
  if (!positive(l.max_linear_velocity) || !positive(l.max_angular_velocity) || !positive(l.max_linear_acceleration) ||
      !positive(l.max_angular_acceleration) || !positive(l.pose_timeout))
    throw std::invalid_argument("PoseJumpDetector: the limits and pose_timeout must be finite and > 0");
  linear_blind_ = l.pose_timeout + l.max_linear_velocity / l.max_linear_acceleration;
  angular_blind_ = l.pose_timeout + l.max_angular_velocity / l.max_angular_acceleration;
}

std::string PoseJumpDetector::beyond(const Pose2D& from, const Pose2D& to, double allowed_distance,
                                     double allowed_angle, const char* what) const {
  const double distance = std::hypot(to.x - from.x, to.y - from.y);
  const double angle = std::abs(normalizeAngle(to.yaw - from.yaw));
  if (distance <= allowed_distance && angle <= allowed_angle) return "";
  char why[200];
  std::snprintf(why, sizeof why, "%s: %s moved %.3f m, %.3f rad at once (at most %.3f m, %.3f rad)", kPoseJumpedReason,
                what, distance, angle, allowed_distance, allowed_angle);
  return why;
}

std::string PoseJumpDetector::observe(const Pose2D& pose, double t) {
  std::string why;
  went_back_ = 0.0;
  if (pose_) {
    // Time gone back: how long passed is unknown, the chair moved at most while blind.
    if (t < pose_t_ - kOutOfOrder) went_back_ = pose_t_ - t;
    const double dt = went_back_ > 0.0 ? std::max(linear_blind_, angular_blind_) : std::max(t - pose_t_, 0.0);
    why = beyond(*pose_, pose, limits_.max_linear_velocity * std::min(dt, linear_blind_) + config_.jump_distance,
                 limits_.max_angular_velocity * std::min(dt, angular_blind_) + config_.jump_angle, "the pose");
  }
  pose_ = pose;
  pose_t_ = t;
  return why;
}

std::string PoseJumpDetector::observeTransform(const Pose2D& transform) {
  std::string why;
  if (transform_) why = beyond(*transform_, transform, config_.jump_distance, config_.jump_angle, "the waypoints' transform");
  transform_ = transform;
  return why;
}

void PoseJumpDetector::forget() {
  pose_.reset();
  transform_.reset();
}

}  // namespace wheelchair_nav
