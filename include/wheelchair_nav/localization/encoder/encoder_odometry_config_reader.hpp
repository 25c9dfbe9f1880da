#pragma once
// The encoder odometry's parameter names, shared by the nodelet and the offline tools.
#include "wheelchair_nav/common/chair_profile.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"

namespace wheelchair_nav {

/// The chair facts of the encoder odometry, from the chair profile: the nominal geometry, the
/// counters' width, and the learned calibration when the profile has one.
inline EncoderOdometryConfig encoderOdometryConfigFromChair(const ChairProfile& chair,
                                                            EncoderOdometryConfig o = EncoderOdometryConfig{}) {
  o.wheel_radius_m = chair.wheel_radius_m;
  o.wheelbase_m = chair.wheelbase_m;
  o.counter_bits = chair.counter_bits;
  o.calibration = chair.has_calibration ? chair.calibration : EncoderCalibration{};
  return o;
}

/// `Params` as for readIcpConfig(). Keys not given keep `o`'s values (e.g. a chair profile's,
/// see encoderOdometryConfigFromChair).
template <typename Params>
EncoderOdometryConfig readEncoderOdometryConfig(const Params& p, EncoderOdometryConfig o = EncoderOdometryConfig{}) {
  o.wheel_radius_m = p.get("wheel_radius", o.wheel_radius_m);
  o.wheelbase_m = p.get("wheelbase", o.wheelbase_m);
  o.counter_bits = p.get("counter_bits", o.counter_bits);
  o.max_wheel_speed = p.get("max_wheel_speed", o.max_wheel_speed);
  o.max_consecutive_rejections = p.get("max_consecutive_rejections", o.max_consecutive_rejections);
  o.wheel_noise_coeff = p.get("wheel_noise_coeff", o.wheel_noise_coeff);
  o.max_reorder_s = p.get("max_reorder", o.max_reorder_s);
  o.stuck_wheel_travel_m = p.get("stuck_wheel_travel", o.stuck_wheel_travel_m);
  p.require(o.validate());
  return o;
}

}  // namespace wheelchair_nav
