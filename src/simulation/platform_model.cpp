#include "wheelchair_nav/simulation/platform_model.hpp"

#include <cmath>
#include <sstream>

namespace wheelchair_nav {
namespace {
bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
}  // namespace

std::string PlatformModel::validate() const {
  std::ostringstream why;
  const auto check = [&why](bool ok, const char* name, double value, const char* range) {
    if (!ok && why.tellp() == 0) why << name << " must be " << range << ", got " << value;
  };
  check(inRange(wheel_radius_m, 0.02, 1.0), "wheel_radius", wheel_radius_m, "in [0.02, 1] m");
  check(inRange(wheelbase_m, 0.1, 3.0), "wheelbase", wheelbase_m, "in [0.1, 3] m");
  check(ticks_per_revolution >= 1 && ticks_per_revolution <= (1 << 24), "ticks_per_revolution",
        ticks_per_revolution, "in [1, 2^24]");
  check(inRange(left_radius_scale, 0.5, 1.5), "left_radius_scale", left_radius_scale, "in [0.5, 1.5]");
  check(inRange(right_radius_scale, 0.5, 1.5), "right_radius_scale", right_radius_scale, "in [0.5, 1.5]");
  check(inRange(wheelbase_scale, 0.5, 1.5), "wheelbase_scale", wheelbase_scale, "in [0.5, 1.5]");
  check(inRange(caster_turn_bias_deg, -30, 30), "caster_turn_bias_deg", caster_turn_bias_deg, "in [-30, 30]");
  check(inRange(caster_turn_sigma_deg, 0, 30), "caster_turn_sigma_deg", caster_turn_sigma_deg, "in [0, 30]");
  check(inRange(caster_settle_time, 0.01, 5), "caster_settle_time", caster_settle_time, "in [0.01, 5] s");
  check(inRange(slip_variance_per_m, 0, 0.1), "slip_variance_per_m", slip_variance_per_m, "in [0, 0.1] m");
  check(inRange(limits.max_linear_velocity, 0.01, 5), "max_linear_velocity", limits.max_linear_velocity, "in [0.01, 5] m/s");
  check(inRange(limits.max_angular_velocity, 0.01, 10), "max_angular_velocity", limits.max_angular_velocity, "in [0.01, 10] rad/s");
  check(inRange(limits.max_linear_acceleration, 0.01, 20), "max_linear_acceleration", limits.max_linear_acceleration, "in [0.01, 20] m/s^2");
  check(inRange(limits.max_angular_acceleration, 0.01, 50), "max_angular_acceleration", limits.max_angular_acceleration, "in [0.01, 50] rad/s^2");
  check(inRange(limits.lag_time_constant, 0, 5), "lag_time_constant", limits.lag_time_constant, "in [0, 5] s");
  check(inRange(limits.deadband_linear, 0, 1), "deadband_linear", limits.deadband_linear, "in [0, 1] m/s");
  check(inRange(limits.deadband_angular, 0, 1), "deadband_angular", limits.deadband_angular, "in [0, 1] rad/s");
  check(inRange(limits.command_timeout, 0.01, 10), "command_timeout", limits.command_timeout, "in [0.01, 10] s");
  return why.str();
}

}  // namespace wheelchair_nav
