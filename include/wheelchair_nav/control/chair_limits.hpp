#pragma once
// The chair's own limits bound every limit in force: live tuning may lower them, never raise
// them past the chair profile's; and the obstacle stop's stop_distance must cover the distance
// the chair needs to stop from the limits in force. ROS-free.
#include <string>
#include <vector>

#include "wheelchair_nav/control/rotate_translate_controller.hpp"

namespace wheelchair_nav {

/// A velocity or acceleration limit asked for and the one used instead.
struct ClampedLimit {
  std::string name;
  double asked = 0.0, used = 0.0;
};

/// Each velocity and acceleration limit of `wanted` at most `chair`'s (a non-finite one is the
/// chair's); the ones changed, in the order max_linear_velocity, max_angular_velocity,
/// max_linear_acceleration, max_angular_acceleration. Gains and tolerances are left alone.
std::vector<ClampedLimit> clampToChairLimits(RotateTranslateConfig& wanted, const RotateTranslateConfig& chair);
/// "max_linear_velocity 2 -> 0.3, ..." for a log line.
std::string describe(const std::vector<ClampedLimit>& clamped);

/// m to stop from `v` m/s at `a` m/s^2 after `reaction_s` of driving on: v t + v^2 / 2a.
double stoppingDistance(double v, double a, double reaction_s);
/// "" when `stop_distance` covers the stopping distance at `limits`' linear velocity and
/// acceleration after `reaction_s` (the nodelet: obstacle_timeout + one control period: the
/// view showing the obstacle may be that old when it is acted on), else "stop_distance: why".
std::string stopDistanceProblem(double stop_distance, const RotateTranslateConfig& limits, double reaction_s);

}  // namespace wheelchair_nav
