#include "wheelchair_nav/control/rotate_translate_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "wheelchair_nav/common/validated.hpp"

namespace wheelchair_nav {
namespace {
// NaN-safe: std::min/std::max pass a NaN through as the limit (a NaN heading would be a full
// speed turn); a non-finite value is no command at all.
double clampAbs(double v, double limit) { return std::isnan(v) ? 0.0 : std::max(-limit, std::min(limit, v)); }
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

std::string RotateTranslateConfig::validate() const {
  std::ostringstream why;
  const auto check = [&why](bool ok, const char* name, double value) {
    if (!ok && why.tellp() == 0) why << name << " must be finite and > 0, got " << value;
  };
  check(positive(max_linear_velocity), "max_linear_velocity", max_linear_velocity);
  check(positive(max_angular_velocity), "max_angular_velocity", max_angular_velocity);
  check(positive(max_linear_acceleration), "max_linear_acceleration", max_linear_acceleration);
  check(positive(max_angular_acceleration), "max_angular_acceleration", max_angular_acceleration);
  check(positive(rotation_gain), "rotation_gain", rotation_gain);
  check(positive(translation_gain), "translation_gain", translation_gain);
  check(heading_correction_gain >= 0 && std::isfinite(heading_correction_gain), "heading_correction_gain",
        heading_correction_gain);
  check(positive(rotate_tolerance), "rotate_tolerance", rotate_tolerance);
  check(positive(realign_threshold), "realign_threshold", realign_threshold);
  check(positive(position_tolerance), "position_tolerance", position_tolerance);
  check(positive(final_heading_tolerance), "final_heading_tolerance", final_heading_tolerance);
  check(positive(max_time_step), "max_time_step", max_time_step);
  if (why.tellp() == 0 && !(min_linear_velocity >= 0 && min_linear_velocity < max_linear_velocity))
    why << "min_linear_velocity must be in [0, max_linear_velocity), got " << min_linear_velocity;
  if (why.tellp() == 0 && !(min_angular_velocity >= 0 && min_angular_velocity < max_angular_velocity))
    why << "min_angular_velocity must be in [0, max_angular_velocity), got " << min_angular_velocity;
  return why.str();
}

const char* toString(ControllerPhase phase) {
  switch (phase) {
    case ControllerPhase::kIdle: return "idle";
    case ControllerPhase::kRotating: return "rotating";
    case ControllerPhase::kTranslating: return "translating";
    case ControllerPhase::kFinalRotation: return "final_rotation";
    case ControllerPhase::kDone: return "done";
  }
  return "unknown";
}

RotateTranslateController::RotateTranslateController(RotateTranslateConfig config)
    : config_(validated(config, "RotateTranslateController")) {}

void RotateTranslateController::setConfig(const RotateTranslateConfig& config) {
  config_ = validated(config, "RotateTranslateController");
}

void RotateTranslateController::setWaypoints(std::vector<Waypoint> waypoints) {
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& wp = waypoints[i];
    if (std::isfinite(wp.x) && std::isfinite(wp.y) && (!wp.yaw || std::isfinite(*wp.yaw))) continue;
    cancel();  // a refused goal supersedes the previous one all the same
    std::ostringstream why;
    why << "waypoint " << i << " of " << waypoints.size() << " is not finite (" << wp.x << ", " << wp.y << ", yaw "
        << (wp.yaw ? std::to_string(*wp.yaw) : "any") << ")";
    throw std::invalid_argument(why.str());
  }
  waypoints_ = std::move(waypoints);
  index_ = 0;
  phase_ = waypoints_.empty() ? ControllerPhase::kIdle : ControllerPhase::kRotating;
}

void RotateTranslateController::cancel() {
  waypoints_.clear();
  index_ = 0;
  phase_ = ControllerPhase::kIdle;
}

VelocityCommand RotateTranslateController::stop() {
  last_ = VelocityCommand{};
  return last_;
}

VelocityCommand RotateTranslateController::rotateTowards(double heading_error, double tolerance,
                                                         bool* done) const {
  *done = std::abs(heading_error) < tolerance;
  if (*done) return {};
  // Proportional, capped so that the acceleration limit can still stop the turn in time.
  const double braking = std::sqrt(2.0 * config_.max_angular_acceleration * std::abs(heading_error));
  double w = clampAbs(config_.rotation_gain * heading_error, std::min(config_.max_angular_velocity, braking));
  if (std::abs(w) < config_.min_angular_velocity) w = std::copysign(config_.min_angular_velocity, w);
  return {0.0, w};
}

VelocityCommand RotateTranslateController::limit(VelocityCommand wanted, double dt) {
  if (!std::isfinite(wanted.linear)) wanted.linear = 0.0;
  if (!std::isfinite(wanted.angular)) wanted.angular = 0.0;
  dt = std::isfinite(dt) ? std::clamp(dt, 0.0, config_.max_time_step) : 0.0;
  // Deceleration is limited too, except towards zero from the rotation/translation switch:
  // the phases already command zero of the other axis, so the ramp keeps motion smooth.
  const double dv = config_.max_linear_acceleration * dt;
  const double dw = config_.max_angular_acceleration * dt;
  last_.linear = last_.linear + clampAbs(wanted.linear - last_.linear, dv);
  last_.angular = last_.angular + clampAbs(wanted.angular - last_.angular, dw);
  return last_;
}

VelocityCommand RotateTranslateController::update(const Pose2D& pose, double dt) {
  VelocityCommand wanted;
  // No heading, no bearing: NaN would pass std::min as "full speed" (the supervisor stops on a
  // non-finite pose first; this is the core's own guard).
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) return limit(wanted, dt);
  // Loop so that a finished phase hands over to the next one within the same step.
  for (int guard = 0; guard < 4; ++guard) {
    if (phase_ == ControllerPhase::kIdle || phase_ == ControllerPhase::kDone) {
      wanted = {};
      break;
    }
    const Waypoint& wp = waypoints_[index_];
    const double dx = wp.x - pose.x, dy = wp.y - pose.y;
    const double distance = std::hypot(dx, dy);
    const double bearing_error = normalizeAngle(std::atan2(dy, dx) - pose.yaw);
    const bool last = index_ + 1 == waypoints_.size();

    if (phase_ == ControllerPhase::kRotating) {
      if (distance < config_.position_tolerance) {
        phase_ = ControllerPhase::kTranslating;
        continue;
      }
      bool done = false;
      wanted = rotateTowards(bearing_error, config_.rotate_tolerance, &done);
      // Translation starts only once the rotation has stopped, as in the paper's scheme.
      if (done && std::abs(last_.angular) <= config_.min_angular_velocity) {
        phase_ = ControllerPhase::kTranslating;
        continue;
      }
      if (done) wanted = {};
      break;
    }
    if (phase_ == ControllerPhase::kTranslating) {
      // Progress along the current heading: passing the waypoint also ends the segment.
      const double along = dx * std::cos(pose.yaw) + dy * std::sin(pose.yaw);
      if (distance < config_.position_tolerance || along <= 0.0) {
        if (last_.linear != 0.0) {  // brake to a standstill before turning
          wanted = {};
          break;
        }
        if (!last) {
          ++index_;
          phase_ = ControllerPhase::kRotating;
        } else {
          phase_ = wp.yaw ? ControllerPhase::kFinalRotation : ControllerPhase::kDone;
        }
        continue;
      }
      if (std::abs(bearing_error) > config_.realign_threshold && distance > 4 * config_.position_tolerance) {
        phase_ = ControllerPhase::kRotating;
        wanted = {};
        break;
      }
      // Brake in time for the acceleration limit: v <= sqrt(2 a d).
      double v = std::min({config_.max_linear_velocity, config_.translation_gain * along,
                           std::sqrt(2.0 * config_.max_linear_acceleration * along)});
      v = std::max(v, config_.min_linear_velocity);
      const double w = distance > 0.1 ? clampAbs(config_.heading_correction_gain * bearing_error,
                                                 0.5 * config_.max_angular_velocity)
                                      : 0.0;
      wanted = {v, w};
      break;
    }
    if (phase_ == ControllerPhase::kFinalRotation) {
      bool done = false;
      wanted = rotateTowards(normalizeAngle(*wp.yaw - pose.yaw), config_.final_heading_tolerance, &done);
      if (done) {
        phase_ = ControllerPhase::kDone;
        wanted = {};
      }
      break;
    }
  }
  if (phase_ == ControllerPhase::kDone) {
    // Done means standing, and no command follows it: a ramp's last slice of the final turn
    // (at most the deadband's speed, 0.01 rad/s at 20 Hz) would be left standing on cmd_vel.
    last_ = VelocityCommand{};
    return last_;
  }
  return limit(wanted, dt);
}

}  // namespace wheelchair_nav
