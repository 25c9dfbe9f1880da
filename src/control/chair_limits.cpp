#include "wheelchair_nav/control/chair_limits.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace wheelchair_nav {

std::vector<ClampedLimit> clampToChairLimits(RotateTranslateConfig& wanted, const RotateTranslateConfig& chair) {
  std::vector<ClampedLimit> clamped;
  const auto clamp = [&clamped](const char* name, double& value, double limit) {
    if (value <= limit) return;  // a NaN is not <= anything: it becomes the chair's too
    clamped.push_back({name, value, limit});
    value = limit;
  };
  clamp("max_linear_velocity", wanted.max_linear_velocity, chair.max_linear_velocity);
  clamp("max_angular_velocity", wanted.max_angular_velocity, chair.max_angular_velocity);
  clamp("max_linear_acceleration", wanted.max_linear_acceleration, chair.max_linear_acceleration);
  clamp("max_angular_acceleration", wanted.max_angular_acceleration, chair.max_angular_acceleration);
  return clamped;
}

std::string describe(const std::vector<ClampedLimit>& clamped) {
  std::ostringstream text;
  for (const ClampedLimit& l : clamped) text << (text.tellp() > 0 ? ", " : "") << l.name << " " << l.asked << " -> " << l.used;
  return text.str();
}

double stoppingDistance(double v, double a, double reaction_s) {
  if (!(a > 0.0)) return std::numeric_limits<double>::infinity();
  return v * reaction_s + v * v / (2.0 * a);
}

std::string stopDistanceProblem(double stop_distance, const RotateTranslateConfig& limits, double reaction_s) {
  const double v = limits.max_linear_velocity, a = limits.max_linear_acceleration;
  const double needed = stoppingDistance(v, a, reaction_s);
  if (stop_distance >= needed) return "";
  char why[256];
  std::snprintf(why, sizeof why,
                "stop_distance: %.2f m is shorter than the stopping distance %.2f m at %.2f m/s and %.2f m/s^2 "
                "(%.2f m in %.2f s to react, then v^2/2a)",
                stop_distance, needed, v, a, v * reaction_s, reaction_s);
  return why;
}

}  // namespace wheelchair_nav
