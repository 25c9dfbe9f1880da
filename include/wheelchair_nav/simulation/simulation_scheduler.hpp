#pragma once
// The simulator's fixed-step schedule: physics at the physics rate, every output (clock,
// encoders, motion capture, camera frames) on a whole number of physics steps.
#include <cstdint>

namespace wheelchair_nav {

struct SimulationRates {
  double physics = 600.0;  ///< Hz; a common multiple of the sensor rates
  double encoder = 100.0;
  double ground_truth = 120.0;
  double camera = 30.0;
  double clock = 200.0;  ///< Hz of /clock messages: every subscriber wakes for each one
};

class SimulationScheduler {
 public:
  /// Sim time starts at 1 s: ros::Time(0) means "latest" in tf.
  static constexpr double kStartTime = 1.0;

  /// What is due at one physics step.
  struct Due {
    bool clock = false, encoders = false, ground_truth = false, camera = false;
  };

  explicit SimulationScheduler(const SimulationRates& rates);

  double dt() const { return dt_; }
  /// Sim time of physics step `step` (0 at kStartTime).
  double physicsTime(int64_t step) const { return kStartTime + step * dt_; }
  /// `camera_burst`: frames at about three times the camera rate (the depth_burst fault).
  Due due(int64_t step, bool camera_burst) const;
  /// Wall seconds after the start by which step `step` is over at `real_time_factor` (> 0).
  double wallDeadline(int64_t step, double real_time_factor) const { return (step + 1) * dt_ / real_time_factor; }
  /// Physics steps between two outputs at `rate` Hz.
  int64_t stepsPer(double rate) const;

 private:
  double physics_rate_, dt_;
  int64_t clock_every_, encoder_every_, truth_every_, camera_every_;
};

}  // namespace wheelchair_nav
