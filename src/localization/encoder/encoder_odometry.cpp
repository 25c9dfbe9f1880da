#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"

#include <cmath>
#include <sstream>

#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"

namespace wheelchair_nav {

std::string EncoderOdometryConfig::validate() const {
  std::ostringstream why;
  if (!(wheel_radius_m > 0.01 && wheel_radius_m < 2.0)) why << "wheel_radius must be in (0.01, 2) m, got " << wheel_radius_m;
  else if (!plausibleWheelbase(wheelbase_m))
    why << "wheelbase must be in [" << kMinWheelbaseM << ", " << kMaxWheelbaseM << "] m, got " << wheelbase_m;
  else if (counter_bits < 8 || counter_bits > 32) why << "counter_bits must be in [8, 32], got " << counter_bits;
  else if (!(max_wheel_speed > 0.0 && std::isfinite(max_wheel_speed))) why << "max_wheel_speed must be > 0, got " << max_wheel_speed;
  else if (max_consecutive_rejections < 1) why << "max_consecutive_rejections must be >= 1, got " << max_consecutive_rejections;
  else if (!(wheel_noise_coeff >= 0.0 && std::isfinite(wheel_noise_coeff))) why << "wheel_noise_coeff must be >= 0, got " << wheel_noise_coeff;
  else if (!(max_reorder_s >= 0.0 && std::isfinite(max_reorder_s))) why << "max_reorder must be >= 0 s, got " << max_reorder_s;
  else if (!(stuck_wheel_travel_m >= 0.0 && std::isfinite(stuck_wheel_travel_m)))
    why << "stuck_wheel_travel must be >= 0 m, got " << stuck_wheel_travel_m;
  else if (const std::string problem = calibration.validate(); !problem.empty())
    why << "calibration." << problem;
  return why.str();
}

const char* toString(EncoderUpdate update) {
  switch (update) {
    case EncoderUpdate::kInitialized: return "initialized";
    case EncoderUpdate::kUpdated: return "updated";
    case EncoderUpdate::kRejectedGlitch: return "rejected glitch";
    case EncoderUpdate::kRebaselined: return "re-baselined";
    case EncoderUpdate::kTimeJumpedBack: return "time jumped back";
    case EncoderUpdate::kDuplicateStamp: return "duplicate stamp";
    case EncoderUpdate::kOutOfOrder: return "out of order";
  }
  return "unknown";
}

EncoderOdometry::EncoderOdometry(EncoderOdometryConfig config) : config_(config) {}

void EncoderOdometry::reset() {
  initialized_ = false;
  rejections_in_row_ = 0;
  travel_while_left_static_ = travel_while_right_static_ = 0.0;
  pose_ = Pose2D{};
  last_increment_ = Pose2D{};
  last_dt_ = 0.0;
  linear_velocity_ = angular_velocity_ = 0.0;
  covariance_.setZero();
  turn_onset_.reset();
}

EncoderUpdate EncoderOdometry::update(double t, int64_t left_ticks, int64_t right_ticks,
                                      uint32_t ticks_per_revolution) {
  if (initialized_ && t < last_t_) {
    if (last_t_ - t <= config_.max_reorder_s) return EncoderUpdate::kOutOfOrder;
    reset();
    initialized_ = true;
    last_t_ = t;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    return EncoderUpdate::kTimeJumpedBack;
  }
  if (!initialized_ || ticks_per_revolution == 0) {
    initialized_ = true;
    last_t_ = t;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    return EncoderUpdate::kInitialized;
  }
  if (t == last_t_) return EncoderUpdate::kDuplicateStamp;

  const double dt = t - last_t_;
  // Each wheel on its effective radius (the nominal one without a calibration).
  const double left_metres_per_tick = 2.0 * M_PI * config_.leftRadius() / ticks_per_revolution;
  const double right_metres_per_tick = 2.0 * M_PI * config_.rightRadius() / ticks_per_revolution;
  const double metres_per_tick = std::max(left_metres_per_tick, right_metres_per_tick);
  const double left_m = tickDelta(last_left_, left_ticks, config_.counter_bits) * left_metres_per_tick;
  const double right_m = tickDelta(last_right_, right_ticks, config_.counter_bits) * right_metres_per_tick;

  // A wheelchair's wheel cannot cover more than max_wheel_speed * dt (plus one tick of
  // quantisation); anything beyond is a corrupted reading, not motion.
  const double plausible_m = config_.max_wheel_speed * dt + metres_per_tick;
  if (std::abs(left_m) > plausible_m || std::abs(right_m) > plausible_m) {
    if (++rejections_in_row_ < config_.max_consecutive_rejections) return EncoderUpdate::kRejectedGlitch;
    // The counters keep disagreeing with the reference: they were reset or replaced.
    rejections_in_row_ = 0;
    last_t_ = t;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    linear_velocity_ = angular_velocity_ = 0.0;
    return EncoderUpdate::kRebaselined;
  }
  rejections_in_row_ = 0;
  travel_while_left_static_ = left_m == 0.0 ? travel_while_left_static_ + std::abs(right_m) : 0.0;
  travel_while_right_static_ = right_m == 0.0 ? travel_while_right_static_ + std::abs(left_m) : 0.0;

  propagateCovariance(left_m, right_m);
  const double wheelbase = config_.effectiveWheelbase();
  last_increment_ = arcIncrement(left_m, right_m, wheelbase);
  const BaseDisplacement disp = wheelToBase(left_m, right_m, wheelbase);
  // The casters' twist at a turn on the spot, when the calibration learned one.
  const double onset = turn_onset_.share(disp.distance_m, disp.rotation_rad, last_t_, t);
  last_increment_.yaw = normalizeAngle(last_increment_.yaw + config_.calibration.turn_onset_yaw_rad * onset);
  pose_ = pose_ * last_increment_;
  linear_velocity_ = disp.distance_m / dt;
  angular_velocity_ = disp.rotation_rad / dt;
  last_dt_ = dt;
  last_t_ = t;
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  return EncoderUpdate::kUpdated;
}

const char* EncoderOdometry::stuckWheel() const {
  if (config_.stuck_wheel_travel_m <= 0.0) return "";
  if (travel_while_left_static_ >= config_.stuck_wheel_travel_m) return "left";
  if (travel_while_right_static_ >= config_.stuck_wheel_travel_m) return "right";
  return "";
}

void EncoderOdometry::propagateCovariance(double left_m, double right_m) {
  // First-order propagation of independent wheel-travel noise (variance grows with the
  // distance each wheel rolls) through the midpoint form of the arc model.
  const double b = config_.effectiveWheelbase();
  const double ds = 0.5 * (left_m + right_m);
  const double dth = (right_m - left_m) / b;
  const double heading = pose_.yaw + 0.5 * dth;
  const double c = std::cos(heading), s = std::sin(heading);

  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -ds * s;
  F(1, 2) = ds * c;
  Eigen::Matrix<double, 3, 2> G;  // d(pose)/d(left, right)
  G << 0.5 * c + ds * s / (2.0 * b), 0.5 * c - ds * s / (2.0 * b),
       0.5 * s - ds * c / (2.0 * b), 0.5 * s + ds * c / (2.0 * b),
       -1.0 / b, 1.0 / b;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
  Q(0, 0) = config_.wheel_noise_coeff * std::abs(left_m);
  Q(1, 1) = config_.wheel_noise_coeff * std::abs(right_m);
  covariance_ = F * covariance_ * F.transpose() + G * Q * G.transpose();
}

}  // namespace wheelchair_nav
