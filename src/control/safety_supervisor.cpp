#include "wheelchair_nav/control/safety_supervisor.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wheelchair_nav {

std::string SafetySupervisorConfig::validate() const {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(pose_timeout)) return "pose_timeout: must be finite and > 0";
  if (!positive(obstacle_timeout)) return "obstacle_timeout: must be finite and > 0";
  if (!positive(clock_timeout)) return "clock_timeout: must be finite and > 0";
  if (!(future_tolerance >= 0.0) || !std::isfinite(future_tolerance)) return "future_tolerance: must be finite and >= 0";
  return "";
}

SafetySupervisor::SafetySupervisor(const SafetySupervisorConfig& config) : config_(config) {
  if (const std::string problem = config_.validate(); !problem.empty()) throw std::invalid_argument(problem);
}

namespace {
std::string stampedAhead(double ahead) {
  char text[64];
  std::snprintf(text, sizeof text, "stamped %.2f s in the future", ahead);
  return text;
}
}  // namespace

SafetyVerdict SafetySupervisor::checkPose(double now, std::optional<double> pose_stamp, bool pose_finite) {
  StampAge age = StampAge::kOld;
  if (pose_stamp) {
    pose_age_ = now - *pose_stamp;
    age = stampAge(now, *pose_stamp, {config_.pose_timeout, config_.future_tolerance});
  }
  const bool stale = age != StampAge::kFresh;
  pose_stale_changed_ = stale != pose_stale_;
  pose_stale_ = stale;
  if (age == StampAge::kFuture) return {SafetyAction::kStop, "stale pose: " + stampedAhead(-pose_age_)};
  if (stale) return {SafetyAction::kStop, "stale pose"};
  if (!pose_finite) return {SafetyAction::kStop, "non-finite pose"};
  return {};
}

void SafetySupervisor::observeObstacle(double stamp, double distance) {
  obstacle_distance_ = distance;
  obstacle_stamp_ = stamp;
  refused_view_.clear();
}

SafetyVerdict SafetySupervisor::checkForward(double now) {
  if (!config_.watch_obstacles) return {};
  const StampAge age = obstacle_stamp_ == 0.0 ? StampAge::kOld
                                              : stampAge(now, obstacle_stamp_, {config_.obstacle_timeout, config_.future_tolerance});
  if (age == StampAge::kFuture)
    return {SafetyAction::kStop, "stale obstacle camera: view " + stampedAhead(obstacle_stamp_ - now)};
  if (age == StampAge::kOld)
    return {SafetyAction::kStop, refused_view_.empty() ? "stale obstacle camera"
                                                       : "stale obstacle camera (last cloud refused: " + refused_view_ + ")"};
  if (obstacle_distance_ < config_.stop_distance && hold_reason_.empty()) {
    char why[96];
    std::snprintf(why, sizeof why, "obstacle %.2f m ahead (held until a new goal)", obstacle_distance_);
    hold_reason_ = why;
  }
  if (hold_reason_.empty()) return {};
  return {SafetyAction::kHold, hold_reason_};
}

SafetySupervisor::ClockEvent SafetySupervisor::watchClock(double ros_now, double wall_now) {
  if (ros_now == 0.0) return ClockEvent::kNone;  // no clock yet
  if (ros_now != clock_seen_) {
    const bool resumed = clock_paused_;
    if (resumed) {
      clock_pause_s_ = wall_now - clock_seen_wall_;
      clock_resumed_ = ros_now;
    }
    clock_paused_ = false;
    clock_seen_ = ros_now;
    clock_seen_wall_ = wall_now;
    return resumed ? ClockEvent::kResumed : ClockEvent::kNone;
  }
  if (!clock_paused_ && wall_now - clock_seen_wall_ > config_.clock_timeout) {
    clock_paused_ = true;
    return ClockEvent::kPaused;
  }
  return ClockEvent::kNone;
}

std::string SafetySupervisor::recentClockPause(double ros_now) const {
  if (clock_resumed_ == 0.0 || ros_now - clock_resumed_ > 3.0) return "";
  char text[128];
  std::snprintf(text, sizeof text, "the clock stood still for %.1f s (wall): a zero velocity was sent", clock_pause_s_);
  return text;
}

}  // namespace wheelchair_nav
