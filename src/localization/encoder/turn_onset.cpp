#include "wheelchair_nav/localization/encoder/turn_onset.hpp"

#include <algorithm>
#include <cmath>

namespace wheelchair_nav {

double TurnOnsetTracker::share(double distance_m, double turn_rad, double t0, double t1) {
  const double dt = t1 - t0;
  if (!(dt > 0.0) || !std::isfinite(distance_m) || !std::isfinite(turn_rad)) return 0.0;
  const bool pivoting = std::abs(turn_rad) > config_.pivot_rate_rad_s * dt &&
                        std::abs(distance_m) < config_.pivot_max_speed * dt;
  if (pivoting && !pivoting_) {
    onset_t_ = t0;
    sign_ = std::copysign(1.0, turn_rad);
  }
  pivoting_ = pivoting;
  if (!(config_.duration_s > 0.0)) return 0.0;
  const double overlap = std::min(t1, onset_t_ + config_.duration_s) - std::max(t0, onset_t_);
  return overlap > 0.0 ? sign_ * overlap / config_.duration_s : 0.0;
}

void TurnOnsetTracker::reset() { *this = TurnOnsetTracker(config_); }

}  // namespace wheelchair_nav
