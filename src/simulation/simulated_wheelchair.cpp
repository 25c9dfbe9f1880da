#include "wheelchair_nav/simulation/simulated_wheelchair.hpp"

#include <algorithm>
#include <cmath>

#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"

namespace wheelchair_nav {
namespace {
double clampAbs(double v, double limit) { return std::max(-limit, std::min(limit, v)); }
double approach(double current, double target, double max_change) {
  return current + clampAbs(target - current, max_change);
}
// Pivoting (turning faster than this while nearly not translating) swivels the casters.
constexpr double kTurnOnsetRate = 0.1;      // rad/s
constexpr double kPivotMaxLinear = 0.05;    // m/s
}  // namespace

SimulatedWheelchair::SimulatedWheelchair(PlatformModel model, Pose2D start, uint64_t seed)
    : model_(model), pose_(start), rng_(seed), caster_rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}

void SimulatedWheelchair::command(double t, double linear, double angular) {
  const DriveLimits& lim = model_.limits;
  cmd_v_ = std::isfinite(linear) ? clampAbs(linear, lim.max_linear_velocity) : 0.0;
  cmd_w_ = std::isfinite(angular) ? clampAbs(angular, lim.max_angular_velocity) : 0.0;
  if (std::abs(cmd_v_) < lim.deadband_linear) cmd_v_ = 0.0;
  if (std::abs(cmd_w_) < lim.deadband_angular) cmd_w_ = 0.0;
  cmd_t_ = t;
}

void SimulatedWheelchair::step(double t, double dt) {
  const DriveLimits& lim = model_.limits;
  const bool fresh = t - cmd_t_ <= lim.command_timeout;
  const double target_v = fresh ? cmd_v_ : 0.0;
  const double target_w = fresh ? cmd_w_ : 0.0;

  // Power-chair controller: first-order lag, then the drive's acceleration limits.
  const double alpha = lim.lag_time_constant > 0.0 ? std::min(1.0, dt / lim.lag_time_constant) : 1.0;
  lagged_v_ += alpha * (target_v - lagged_v_);
  lagged_w_ += alpha * (target_w - lagged_w_);
  v_ = approach(v_, lagged_v_, lim.max_linear_acceleration * dt);
  w_ = approach(w_, lagged_w_, lim.max_angular_acceleration * dt);

  // The motor controller spins the wheels as the nominal geometry says; the encoders see
  // exactly that rotation.
  const double b_nominal = model_.wheelbase_m;
  const double r_nominal = model_.wheel_radius_m;
  const double left_rate = (v_ - 0.5 * w_ * b_nominal) / r_nominal;
  const double right_rate = (v_ + 0.5 * w_ * b_nominal) / r_nominal;
  left_angle_ += left_rate * dt;
  right_angle_ += right_rate * dt;

  // The floor sees the effective radii, the effective wheelbase and slip.
  double left_m = left_rate * dt * r_nominal * model_.left_radius_scale;
  double right_m = right_rate * dt * r_nominal * model_.right_radius_scale;
  if (model_.slip_variance_per_m > 0.0) {
    left_m += normal_(rng_) * std::sqrt(model_.slip_variance_per_m * std::abs(left_m));
    right_m += normal_(rng_) * std::sqrt(model_.slip_variance_per_m * std::abs(right_m));
  }
  const double b_true = b_nominal * model_.wheelbase_scale;

  // Casters swivel at each turn onset and twist the chair by a bias plus a random amount.
  const bool turning = std::abs(w_) > kTurnOnsetRate && std::abs(v_) < kPivotMaxLinear;
  if (turning && !turning_) {
    const double deg = model_.caster_turn_bias_deg + model_.caster_turn_sigma_deg * caster_normal_(caster_rng_);
    caster_rate_ = std::copysign(deg * M_PI / 180.0, w_) / model_.caster_settle_time;
    caster_time_left_ = model_.caster_settle_time;
  }
  turning_ = turning;
  double caster_dtheta = 0.0;
  if (caster_time_left_ > 0.0) {
    const double h = std::min(dt, caster_time_left_);
    caster_dtheta = caster_rate_ * h;
    caster_time_left_ -= h;
  }

  Pose2D increment = arcIncrement(left_m, right_m, b_true);
  increment.yaw = normalizeAngle(increment.yaw + caster_dtheta);
  pose_ = pose_ * increment;
}

int64_t SimulatedWheelchair::leftTicks() const {
  return static_cast<int64_t>(std::floor(left_angle_ / (2.0 * M_PI) * model_.ticks_per_revolution));
}
int64_t SimulatedWheelchair::rightTicks() const {
  return static_cast<int64_t>(std::floor(right_angle_ / (2.0 * M_PI) * model_.ticks_per_revolution));
}

}  // namespace wheelchair_nav
