#include "wheelchair_nav/control/pose_jump_detector.hpp"

#include <cstdio>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

std::string PoseJumpConfig::validate() const {
  if (!positive(jump_distance)) return "pose_jump_distance: must be finite and > 0";
  if (!positive(jump_angle)) return "pose_jump_angle: must be finite and > 0";
  return "";
}

PoseJumpDetector::PoseJumpDetector(const PoseJumpConfig& config, double max_linear_velocity, double max_angular_velocity)
    : config_(config), max_linear_velocity_(max_linear_velocity), max_angular_velocity_(max_angular_velocity) {
  if (const std::string problem = config_.validate(); !problem.empty()) throw std::invalid_argument(problem);
  if (!positive(max_linear_velocity) || !positive(max_angular_velocity))
    throw std::invalid_argument("PoseJumpDetector: the velocity limits must be finite and > 0");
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
  if (pose_) {
    const double dt = std::abs(t - pose_t_);
    why = beyond(*pose_, pose, max_linear_velocity_ * dt + config_.jump_distance,
                 max_angular_velocity_ * dt + config_.jump_angle, "the pose");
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
