#pragma once
// The paper's waypoint controller (section IV-A): rotate in place to face the next waypoint,
// then translate to it with a small heading correction; at the last one, rotate to the goal
// heading. Closed on whatever pose it is given (encoder-only or ICP-updated odometry).
#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

struct RotateTranslateConfig {
  double max_linear_velocity = 0.3;   // m/s
  double max_angular_velocity = 0.5;  // rad/s
  double max_linear_acceleration = 0.3;   // m/s^2, applied to the commands
  double max_angular_acceleration = 0.8;  // rad/s^2
  double min_linear_velocity = 0.03;  // m/s, above the drive's deadband
  double min_angular_velocity = 0.05; // rad/s, above the drive's deadband
  double rotation_gain = 1.5;         // rad/s per rad of heading error while rotating
  double translation_gain = 0.8;      // m/s per m of remaining distance
  double heading_correction_gain = 1.0;  // rad/s per rad while translating
  double rotate_tolerance = 0.01;      // rad: rotation phase done
  double realign_threshold = 0.35;    // rad: while translating, stop and rotate again past this
  double position_tolerance = 0.02;   // m: waypoint reached
  double final_heading_tolerance = 0.01;  // rad
  /// s: a longer step (a late tick) counts as this long, so that it cannot skip the
  /// acceleration limit; the nodelet sets two control periods.
  double max_time_step = 0.1;
  std::string validate() const;
};

struct Waypoint {
  double x = 0.0, y = 0.0;
  std::optional<double> yaw;  // goal heading, used at the last waypoint only
};

struct VelocityCommand {
  double linear = 0.0;
  double angular = 0.0;
};

enum class ControllerPhase { kIdle, kRotating, kTranslating, kFinalRotation, kDone };
const char* toString(ControllerPhase phase);

class RotateTranslateController {
 public:
  explicit RotateTranslateController(RotateTranslateConfig config);

  /// Throws std::invalid_argument naming the waypoint when one is not finite (x, y, or a goal
  /// heading that is NaN: a turn that would never end); the previous goal is cancelled then too.
  void setWaypoints(std::vector<Waypoint> waypoints);
  void cancel();
  /// One control step at pose `pose`, dt after the previous one (at most max_time_step counts);
  /// the command it returns respects the configured velocity and acceleration limits, and
  /// is zero where a non-finite value (a NaN heading) would have reached it.
  VelocityCommand update(const Pose2D& pose, double dt);
  /// Command to stop now (still acceleration-limited is NOT wanted here: safety stops are
  /// immediate), and the limiter forgets its state.
  VelocityCommand stop();

  ControllerPhase phase() const { return phase_; }
  size_t waypointIndex() const { return index_; }
  size_t waypointCount() const { return waypoints_.size(); }
  const RotateTranslateConfig& config() const { return config_; }
  /// New limits and gains (live tuning); the goal and its progress are kept. Throws
  /// std::invalid_argument, keeping the old ones, when config.validate() fails.
  void setConfig(const RotateTranslateConfig& config);

 private:
  VelocityCommand rotateTowards(double heading_error, double tolerance, bool* done) const;
  VelocityCommand limit(VelocityCommand wanted, double dt);

  RotateTranslateConfig config_;
  std::vector<Waypoint> waypoints_;
  size_t index_ = 0;
  ControllerPhase phase_ = ControllerPhase::kIdle;
  VelocityCommand last_;
};

}  // namespace wheelchair_nav
