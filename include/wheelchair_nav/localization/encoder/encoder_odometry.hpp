#pragma once
// Encoder-only dead reckoning (paper section III-A) with the defensive checks a real
// wheelchair's counters and a replayed bag need: wrap-around, glitches, time going back.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>

#include "wheelchair_nav/localization/encoder/encoder_calibration.hpp"
#include "wheelchair_nav/localization/encoder/turn_onset.hpp"
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

struct EncoderOdometryConfig {
  double wheel_radius_m = kNominalWheelRadiusM;  // nominal (uncalibrated) radius, as the paper used
  double wheelbase_m = kNominalWheelbaseM;       // nominal distance between the drive wheels
  int counter_bits = 32;          // width of the hardware counters (they wrap at 2^bits)
  double max_wheel_speed = 3.0;   // m/s; a faster apparent wheel motion is a glitch
  int max_consecutive_rejections = 5;  // then the counters really jumped: re-baseline
  double wheel_noise_coeff = 1e-4;     // m: variance of each wheel's travel = coeff * |travel|
  /// s: a reading at most this much older than the last one arrived out of order and is
  /// ignored (the counters are cumulative: nothing is lost); older still, time jumped back.
  double max_reorder_s = 0.5;
  /// m: one wheel's counter not moving a tick while the other wheel rolls this far is
  /// reported (stuckWheel()): a stuck counter, or a turn about that wheel. 0: not checked.
  double stuck_wheel_travel_m = 0.3;
  /// The chair's learned calibration (the chair profile's `calibration:` block): the odometry
  /// integrates with the effective radii (wheel_radius_m x left/right_radius_scale) and
  /// wheelbase (wheelbase_m x wheelbase_scale). Default: the nominal geometry.
  EncoderCalibration calibration;
  double leftRadius() const { return wheel_radius_m * calibration.left_radius_scale; }
  double rightRadius() const { return wheel_radius_m * calibration.right_radius_scale; }
  double effectiveWheelbase() const { return wheelbase_m * calibration.wheelbase_scale; }
  /// Empty when valid, else the name of the first bad parameter and why.
  std::string validate() const;
};

enum class EncoderUpdate {
  kInitialized,     // first reading: reference set, no motion
  kUpdated,         // pose advanced
  kRejectedGlitch,  // implausible jump ignored, reference kept
  kRebaselined,     // several implausible readings in a row: accepted as the new reference
  kTimeJumpedBack,  // stamp older than the last one by more than max_reorder_s (looping bag): state reset
  kDuplicateStamp,  // same stamp as the last reading: ignored
  kOutOfOrder,      // stamp older than the last one by at most max_reorder_s: ignored
};
const char* toString(EncoderUpdate update);

class EncoderOdometry {
 public:
  explicit EncoderOdometry(EncoderOdometryConfig config);

  /// Feeds one reading of both cumulative counters at time `t` [s].
  EncoderUpdate update(double t, int64_t left_ticks, int64_t right_ticks, uint32_t ticks_per_revolution);

  /// Forgets everything: next reading re-initialises at the origin.
  void reset();

  const Pose2D& pose() const { return pose_; }
  /// Pose covariance (x, y, yaw), propagated from the wheel-travel noise model.
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  /// Local motion of the last accepted interval (eq. 7) and that interval's length [s].
  const Pose2D& lastIncrement() const { return last_increment_; }
  double lastInterval() const { return last_dt_; }
  /// Base velocities over the last interval.
  double linearVelocity() const { return linear_velocity_; }
  double angularVelocity() const { return angular_velocity_; }
  bool initialized() const { return initialized_; }
  /// "left" or "right" while that wheel's counter has stood still for stuck_wheel_travel_m
  /// of the other wheel's travel, else "". The odometry integrates it regardless: the
  /// encoders alone cannot tell a stuck counter from a turn about that wheel.
  const char* stuckWheel() const;
  /// The other wheel's travel [m] since the stuck wheel's counter last moved.
  double stuckWheelTravel() const { return std::max(travel_while_left_static_, travel_while_right_static_); }
  double lastStamp() const { return last_t_; }
  const EncoderOdometryConfig& config() const { return config_; }

 private:
  TurnOnsetTracker turn_onset_;  // the casters' twist at each turn on the spot (calibration)
  void propagateCovariance(double left_m, double right_m);

  EncoderOdometryConfig config_;
  bool initialized_ = false;
  double last_t_ = 0.0;
  int64_t last_left_ = 0;
  int64_t last_right_ = 0;
  int rejections_in_row_ = 0;
  double travel_while_left_static_ = 0.0, travel_while_right_static_ = 0.0;
  Pose2D pose_;
  Pose2D last_increment_;
  double last_dt_ = 0.0;
  double linear_velocity_ = 0.0;
  double angular_velocity_ = 0.0;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();
};

}  // namespace wheelchair_nav
