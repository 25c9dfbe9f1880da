#include "wheelchair_nav/control/drive_watchdog.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wheelchair_nav/common/validated.hpp"

namespace wheelchair_nav {

std::string DriveWatchdogConfig::validate() const {
  // Above 2 s a silent controller would leave a person moving for metres.
  if (!(timeout > 0.0 && timeout <= 2.0)) return "timeout: must be in (0, 2] s";
  if (!(future_tolerance >= 0.0 && future_tolerance < timeout)) return "future_tolerance: must be in [0, timeout)";
  // The drive must hear from the watchdog several times per timeout, or the timeout means nothing.
  if (!(rate >= 2.0 / timeout && rate <= 1000.0)) return "rate: must be in [2 / timeout, 1000] Hz";
  if (!(max_linear_acceleration > 0.0 && std::isfinite(max_linear_acceleration)))
    return "max_linear_acceleration: must be finite and > 0";
  if (!(max_angular_acceleration > 0.0 && std::isfinite(max_angular_acceleration)))
    return "max_angular_acceleration: must be finite and > 0";
  return "";
}

DriveWatchdog::DriveWatchdog(const DriveWatchdogConfig& config)
    : config_(validated(config, "DriveWatchdog")), freshness_{config.timeout, config.future_tolerance} {}

void DriveWatchdog::observe(const DriveCommand& command, double now) {
  last_finite_ = std::isfinite(command.linear) && std::isfinite(command.angular);
  last_ = command;
  received_ = now;
  have_command_ = true;
}

namespace {
// `target`, its magnitude raised from `current` by at most `step` (a fall, or a change of sign
// through zero, passes at once: braking is the drive's).
double limitRise(double target, double current, double step) {
  if (target * current < 0.0) current = 0.0;
  if (std::abs(target) <= std::abs(current)) return target;
  return std::copysign(std::min(std::abs(target), std::abs(current) + step), target);
}
}  // namespace

DriveCommand DriveWatchdog::output(double now) {
  const bool was_passing = passing_;
  DriveCommand out = decide(now, was_passing);
  const bool moving = passed_.linear != 0.0 || passed_.angular != 0.0;
  just_stopped_moving_ = !passing_ && moving && !stopped_moving_;
  if (just_stopped_moving_ || clock_stood_) ramping_ = true;
  clock_stood_ = false;
  if (passing_) {
    if (ramping_) out = ramped(out, now);
    passed_ = out;
  }
  stopped_moving_ = !passing_ && (stopped_moving_ || moving);
  sent_ = out;
  sent_at_ = now;
  return out;
}

DriveCommand DriveWatchdog::ramped(const DriveCommand& target, double now) {
  // At most one timeout's worth of rise per output: a gap in the ticks is no licence to jump.
  const double dt = std::clamp(now - sent_at_, 0.0, config_.timeout);
  const DriveCommand out{limitRise(target.linear, sent_.linear, config_.max_linear_acceleration * dt),
                         limitRise(target.angular, sent_.angular, config_.max_angular_acceleration * dt)};
  ramping_ = out.linear != target.linear || out.angular != target.angular;
  return out;
}

bool DriveWatchdog::clockStoodStill(double ros_now, double wall_now) {
  if (ros_now != clock_seen_) {
    clock_seen_ = ros_now;
    clock_seen_wall_ = wall_now;
    return false;
  }
  const bool moving = sent_.linear != 0.0 || sent_.angular != 0.0;
  if (!moving || wall_now - clock_seen_wall_ <= config_.timeout) return false;
  sent_ = {};
  clock_stood_ = true;
  reason_ = "the clock stood still: zero sent on the wall clock";
  return true;
}

DriveCommand DriveWatchdog::decide(double now, bool was_passing) {
  passing_ = false;
  if (!have_command_) {
    reason_ = "no command yet";
    return {};
  }
  command_age_ = now - received_;
  const StampAge age = stampAge(now, received_, freshness_);
  char why[128];
  if (age == StampAge::kOld) {
    std::snprintf(why, sizeof why, "no command for %.2f s (timeout %.2f s)", command_age_, config_.timeout);
    reason_ = why;
    if (was_passing) ++timeouts_;
    return {};
  }
  if (age == StampAge::kFuture) {
    std::snprintf(why, sizeof why, "the clock went back %.2f s since the last command", -command_age_);
    reason_ = why;
    return {};
  }
  if (!last_finite_) {
    reason_ = "non-finite command refused";
    return {};
  }
  passing_ = true;
  reason_.clear();
  return last_;
}

}  // namespace wheelchair_nav
