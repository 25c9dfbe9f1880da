#include "wheelchair_nav/control/drive_watchdog.hpp"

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

DriveCommand DriveWatchdog::output(double now) {
  const bool was_passing = passing_;
  const DriveCommand out = decide(now, was_passing);
  const bool moving = passed_.linear != 0.0 || passed_.angular != 0.0;
  just_stopped_moving_ = !passing_ && moving && !stopped_moving_;
  if (passing_) passed_ = out;
  stopped_moving_ = !passing_ && (stopped_moving_ || moving);
  return out;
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
