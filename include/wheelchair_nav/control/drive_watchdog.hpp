#pragma once
// The last link before the motors: the drive gets the controller's command only while that
// command is fresh. When the controller goes silent (its nodelet manager crashed, its queue is
// blocked, the clock went back) the drive gets zero after `timeout`, and keeps getting zero
// until a fresh command arrives. A controller that stalled does not know it was zeroed and
// resumes at its old speed: after a zero in place of a moving command the watchdog ramps back
// up at the chair's accelerations, so the person never gets a step. ROS-free: times in seconds;
// the caller says when a command arrived and asks at its own tick what the drive must be sent.
#include <string>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

struct DriveWatchdogConfig {
  double timeout = 0.2;            ///< s without a command: the drive gets zero
  double future_tolerance = 0.05;  ///< s: a command received "ahead" of now (time went back) is stale
  double rate = 50.0;              ///< Hz: how often the drive is sent the current command
  double max_linear_acceleration = 0.3;   ///< m/s^2: the chair profile's, for the ramp after a zero
  double max_angular_acceleration = 0.8;  ///< rad/s^2: likewise
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

struct DriveCommand {
  double linear = 0.0;   ///< m/s
  double angular = 0.0;  ///< rad/s
};

class DriveWatchdog {
 public:
  explicit DriveWatchdog(const DriveWatchdogConfig& config);

  /// A command from the controller, received at `now`. A non-finite one is refused (the drive
  /// gets zero) and said so by reason().
  void observe(const DriveCommand& command, double now);
  /// What the drive must be sent at `now`: the last command while fresh (ramped up at the
  /// accelerations after a zero that replaced a moving command), else zero.
  DriveCommand output(double now);
  /// On a wall-clock tick: `ros_now` has not moved for `timeout` of wall time (`wall_now`) while
  /// the drive was sent motion: the clock's source died or paused and no ROS-time tick will
  /// come; true once, and the drive must be sent zero (the watchdog then ramps as after a zero).
  bool clockStoodStill(double ros_now, double wall_now);

  /// Whether the last output() was the controller's command (false: zero for a reason).
  bool passing() const { return passing_; }
  /// Why the last output() was zero ("" while passing).
  const std::string& reason() const { return reason_; }
  /// How many times output() went from passing to zero for a timeout.
  unsigned timeouts() const { return timeouts_; }
  /// Whether the drive gets zero in place of a moving command (the controller fell silent, or
  /// sent garbage, while the chair moved), until a fresh command passes again.
  bool stoppedAMovingChair() const { return stopped_moving_; }
  /// Whether the last output() was the first zero in place of a moving command.
  bool justStoppedAMovingChair() const { return just_stopped_moving_; }
  /// The last command passed to the drive.
  const DriveCommand& lastPassed() const { return passed_; }
  /// s since the last command at the last output() (-1: none yet).
  double commandAge() const { return command_age_; }
  const DriveWatchdogConfig& config() const { return config_; }

 private:
  DriveCommand decide(double now, bool was_passing);
  DriveCommand ramped(const DriveCommand& target, double now);

  DriveWatchdogConfig config_;
  StampFreshness freshness_;
  DriveCommand last_, passed_;
  bool have_command_ = false, last_finite_ = true, passing_ = false;
  bool stopped_moving_ = false, just_stopped_moving_ = false;
  bool ramping_ = false;     // back up from a zero at the accelerations
  DriveCommand sent_;        // the last output
  double sent_at_ = 0.0;     // its ROS time
  double clock_seen_ = -1.0, clock_seen_wall_ = 0.0;
  bool clock_stood_ = false;
  double received_ = 0.0, command_age_ = -1.0;
  unsigned timeouts_ = 0;
  std::string reason_ = "no command yet";
};

}  // namespace wheelchair_nav
