#pragma once
// The encoder odometry's parameter names, shared by the nodelet and the offline tools.
#include <exception>
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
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
/// see encoderOdometryConfigFromChair). The nominal geometry is the chair profile's alone:
/// wheel_radius, wheelbase or ticks_per_revolution given here fail.
template <typename Params>
EncoderOdometryConfig readEncoderOdometryConfig(const Params& p, EncoderOdometryConfig o = EncoderOdometryConfig{}) {
  for (const char* moved : {"wheel_radius", "wheelbase", "ticks_per_revolution"})
    if (p.has(moved)) p.fail(moved, "is a chair fact: set it in the chair profile (chair_file), not here");
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, o, counter_bits, max_wheel_speed, max_consecutive_rejections, wheel_noise_coeff);
  o.max_reorder_s = p.get("max_reorder", o.max_reorder_s);
  o.stuck_wheel_travel_m = p.get("stuck_wheel_travel", o.stuck_wheel_travel_m);
  p.require(o.validate());
  return o;
}

/// The encoder odometry nodelet's settings: the chair profile, the odometry's, the node's own.
struct EncoderOdometryNodeConfig {
  std::string chair_file;
  ChairProfile chair;
  EncoderOdometryConfig odometry;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool publish_tf = true;
  double stall_timeout = 0.5;  // s without readings before warning that the stream stalled
  // s: a reading stamped further ahead of the clock is refused (the counters are cumulative:
  // the next good reading carries its ticks); kept, it would leave tf's newest pose in the
  // future, and the odometry would reset when the stamps came back. The default and its reason:
  // stamp_freshness.hpp.
  double future_tolerance = 0.2;
  int ticks_per_revolution = 0;  // 0: trust the message's field
  double expected_rate = 100.0;  // Hz of wheel_encoders, for /diagnostics (half to double is fine)
  std::string input = "wheel_encoders";  // or joint_states
  bool joint_states = false;     // input: joint_states (else wheel_encoders)
  std::string left_wheel_joint = "left_wheel_joint", right_wheel_joint = "right_wheel_joint";
};

/// `Params` as for readIcpConfig() (config/encoder_odometry.yaml's keys, and chair_file,
/// `default_chair_file` when not given).
template <typename Params>
EncoderOdometryNodeConfig readEncoderOdometryNodeConfig(const Params& p, const std::string& default_chair_file) {
  EncoderOdometryNodeConfig c;
  // The chair facts live in one place, the chair profile; counter_bits may be overridden
  // (bench faults injects a 16-bit counter wrap with it).
  c.chair_file = p.nonEmpty("chair_file", default_chair_file);
  try {
    c.chair = loadChairProfile(c.chair_file);
  } catch (const std::exception& e) {
    p.fail("chair_file", e.what());
  }
  c.odometry = readEncoderOdometryConfig(p, encoderOdometryConfigFromChair(c.chair));
  p.uniqueFrames({{"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
  c.publish_tf = p.get("publish_tf", c.publish_tf);
  c.stall_timeout = p.positive("stall_timeout", c.stall_timeout);
  c.future_tolerance = p.nonNegative("future_tolerance", c.future_tolerance);
  c.ticks_per_revolution = c.chair.ticks_per_revolution;
  c.expected_rate = p.positive("expected_rate", c.expected_rate);
  c.input = p.get("input", c.input);
  if (c.input != "wheel_encoders" && c.input != "joint_states")
    p.fail("input", "must be wheel_encoders or joint_states, got '" + c.input + "'");
  c.joint_states = c.input == "joint_states";
  p.differentNames("left_wheel_joint", c.left_wheel_joint, "right_wheel_joint", c.right_wheel_joint);
  if (c.joint_states && c.ticks_per_revolution == 0)
    p.fail("input", "joint_states needs the chair profile's ticks_per_revolution > 0 (the resolution to quantise to; "
                    "chair_file '" + c.chair_file + "')");
  return c;
}

}  // namespace wheelchair_nav
