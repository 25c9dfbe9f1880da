#pragma once
// Ground-truth motion of the simulated power wheelchair and what its wheel encoders read.
#include <cstdint>
#include <random>

#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

class SimulatedWheelchair {
 public:
  SimulatedWheelchair(PlatformModel model, Pose2D start, uint64_t seed);

  /// Velocity command [m/s, rad/s] received at time t (the chair's watchdog uses t).
  void command(double t, double linear, double angular);
  /// Advances the physics by dt to time t + dt.
  void step(double t, double dt);

  const Pose2D& truePose() const { return pose_; }
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return w_; }
  /// Cumulative encoder ticks since start (not wrapped; the sensor wraps them).
  int64_t leftTicks() const;
  int64_t rightTicks() const;
  const PlatformModel& model() const { return model_; }

 private:
  PlatformModel model_;
  Pose2D pose_;
  std::mt19937_64 rng_;         // slip, one draw per wheel per step
  std::mt19937_64 caster_rng_;  // its own stream: the k-th turn gets the k-th draw, however timed
  std::normal_distribution<double> normal_{0.0, 1.0};         // caches pairs: one per stream
  std::normal_distribution<double> caster_normal_{0.0, 1.0};
  double cmd_v_ = 0.0, cmd_w_ = 0.0, cmd_t_ = -1e9;
  double lagged_v_ = 0.0, lagged_w_ = 0.0;  // actuator state after the lag
  double v_ = 0.0, w_ = 0.0;                // body velocities after acceleration limits
  double left_angle_ = 0.0, right_angle_ = 0.0;  // wheel shaft angles [rad]
  bool turning_ = false;
  double caster_rate_ = 0.0;        // rad/s of caster disturbance still being applied
  double caster_time_left_ = 0.0;
};

}  // namespace wheelchair_nav
