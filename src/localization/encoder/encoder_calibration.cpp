#include "wheelchair_nav/localization/encoder/encoder_calibration.hpp"

#include <cmath>
#include <cstdio>

#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"

namespace wheelchair_nav {

namespace {
/// sin(x) / x, exact near 0.
double sinc(double x) { return std::abs(x) < 1e-6 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
}  // namespace

std::string EncoderCalibration::validate() const {
  const auto factor = [](double v) { return std::isfinite(v) && v >= 0.5 && v <= 2.0; };
  const auto sigma = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!factor(wheelbase_scale)) return "wheelbase_scale: must be finite and within [0.5, 2]";
  if (!factor(left_radius_scale)) return "left_radius_scale: must be finite and within [0.5, 2]";
  if (!factor(right_radius_scale)) return "right_radius_scale: must be finite and within [0.5, 2]";
  if (!(std::isfinite(turn_onset_yaw_rad) && std::abs(turn_onset_yaw_rad) <= 0.2))
    return "turn_onset_yaw: must be finite and within +-0.2 rad";
  if (!sigma(turn_onset_yaw_sigma)) return "turn_onset_yaw_sigma: must be finite and >= 0";
  if (!sigma(wheelbase_scale_sigma)) return "wheelbase_scale_sigma: must be finite and >= 0";
  if (!sigma(radius_ratio_sigma)) return "radius_ratio_sigma: must be finite and >= 0";
  if (!sigma(distance_scale_sigma)) return "distance_scale_sigma: must be finite and >= 0";
  return "";
}

std::string describeCalibration(const EncoderCalibration& c) {
  char text[320];
  std::snprintf(text, sizeof(text),
                "wheelbase scale %.4f +- %.4f, radius ratio %.5f +- %.5f, distance scale %.4f +- %.4f, "
                "turn-onset twist %.2f +- %.2f deg",
                c.wheelbase_scale, c.wheelbase_scale_sigma, c.radiusRatio(), c.radius_ratio_sigma, c.distanceScale(),
                c.distance_scale_sigma, c.turn_onset_yaw_rad * 180 / M_PI, c.turn_onset_yaw_sigma * 180 / M_PI);
  return text;
}

WheelTravels wheelTravelsFromArc(const Pose2D& planar, double wheelbase_m) {
  // On an arc turning by dyaw the chord points along dyaw / 2 and is s * sinc(dyaw / 2) long.
  const double dyaw = planar.yaw;
  const double chord = std::hypot(planar.x, planar.y);
  const double along = planar.x * std::cos(0.5 * dyaw) + planar.y * std::sin(0.5 * dyaw);
  const double distance = std::copysign(chord / sinc(0.5 * dyaw), along);
  return {distance - 0.5 * dyaw * wheelbase_m, distance + 0.5 * dyaw * wheelbase_m};
}

Vector6d recalibrateIncrement(const Vector6d& nominal, double nominal_wheelbase_m, const EncoderCalibration& assumed,
                              const EncoderCalibration& actual, double onset_share) {
  // The travels the counters measured, in nominal-radius metres, under the assumed geometry.
  const WheelTravels assumed_travels =
      wheelTravelsFromArc(pose2DFromIncrement(nominal), assumed.wheelbase_scale * nominal_wheelbase_m);
  const double left_ticks_m = assumed_travels.left_m / assumed.left_radius_scale;
  const double right_ticks_m = assumed_travels.right_m / assumed.right_radius_scale;
  const Pose2D corrected = arcIncrement(actual.left_radius_scale * left_ticks_m,
                                        actual.right_radius_scale * right_ticks_m,
                                        actual.wheelbase_scale * nominal_wheelbase_m);
  Vector6d out = nominal;
  out[kIncX] = corrected.x;
  out[kIncY] = corrected.y;
  out[kIncYaw] = normalizeAngle(corrected.yaw + (actual.turn_onset_yaw_rad - assumed.turn_onset_yaw_rad) * onset_share);
  return out;
}

}  // namespace wheelchair_nav
