#pragma once
// The simulated wheelchair: nominal geometry (what the odometry is told), the true effective
// geometry and disturbances (what the floor does), and the drive's limits. The `paper`
// profile reproduces the uncalibrated platform of Mashali et al. (about 10 % of distance and
// 7.5 % of rotation encoder drift per 2 x 2 m square loop).
#include <string>
#include <vector>

#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {

struct DriveLimits {
  double max_linear_velocity = 0.6;      // m/s
  double max_angular_velocity = 1.0;     // rad/s
  double max_linear_acceleration = 0.5;  // m/s^2
  double max_angular_acceleration = 1.5; // rad/s^2
  double lag_time_constant = 0.15;       // s, first-order actuator lag of the power-chair controller
  double deadband_linear = 0.02;         // m/s, commands below this do not move the chair
  double deadband_angular = 0.03;        // rad/s
  double command_timeout = 0.5;          // s, the chair's own watchdog stops it without commands
};

struct PlatformModel {
  // Nominal, uncalibrated values (the odometry's parameters).
  double wheel_radius_m = 0.17;
  double wheelbase_m = 0.56;
  int ticks_per_revolution = 4096;  // H5 optical shaft encoder, 1024 CPR in quadrature
  // Systematic errors: effective / nominal.
  double left_radius_scale = 1.0;
  double right_radius_scale = 1.0;
  double wheelbase_scale = 1.0;
  // Caster-induced heading disturbance at every turn onset [deg]: a bias signed with the turn
  // (negative: the chair turns less than its wheels say) and a random part.
  double caster_turn_bias_deg = 0.0;
  double caster_turn_sigma_deg = 0.0;
  double caster_settle_time = 0.5;  // s over which that disturbance acts
  // Non-systematic: variance of each wheel's ground travel per metre rolled [m] (slip).
  double slip_variance_per_m = 0.0;
  DriveLimits limits;
  std::vector<CameraMount> cameras;

  /// Empty when valid, else the name of the first bad parameter and why.
  std::string validate() const;
};

/// Reads a platform profile (config/platform_<name>.yaml); throws std::runtime_error naming
/// the file and the bad key, or the parameter that fails validate().
PlatformModel loadPlatformYaml(const std::string& path);
PlatformModel parsePlatformYaml(const std::string& yaml_text, const std::string& source = "<string>");

}  // namespace wheelchair_nav
