#include "wheelchair_nav/localization/fusion/encoder_noise_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {
namespace {

bool nonNegativeFinite(double v) { return std::isfinite(v) && v >= 0.0; }

/// The estimate's sigma, or the prior when it has none.
double sigmaOr(double estimated, double prior) { return estimated > 0.0 ? estimated : prior; }

}  // namespace

std::string EncoderNoiseModelConfig::validate() const {
  if (!plausibleWheelbase(nominal_wheelbase_m)) return "nominal_wheelbase_m: must be a plausible wheelbase";
  if (!(std::isfinite(wheel_radius_m) && wheel_radius_m > 0.0)) return "wheel_radius_m: must be finite and > 0";
  if (ticks_per_revolution < 0) return "ticks_per_revolution: must be >= 0 (0: unknown)";
  if (!nonNegativeFinite(wheel_noise_per_sqrt_m) || wheel_noise_per_sqrt_m >= 1.0)
    return "wheel_noise_per_sqrt_m: must be in [0, 1)";
  if (!nonNegativeFinite(wheelbase_scale_sigma) || wheelbase_scale_sigma >= 0.5)
    return "wheelbase_scale_sigma: must be in [0, 0.5)";
  if (!nonNegativeFinite(radius_ratio_sigma) || radius_ratio_sigma >= 0.5) return "radius_ratio_sigma: must be in [0, 0.5)";
  if (!nonNegativeFinite(distance_scale_sigma) || distance_scale_sigma >= 0.5)
    return "distance_scale_sigma: must be in [0, 0.5)";
  if (!nonNegativeFinite(turn_onset_sigma_rad) || turn_onset_sigma_rad > 0.5)
    return "turn_onset_sigma: must be in [0, 0.5]";
  if (!(std::isfinite(systematic_correlation_s) && systematic_correlation_s >= 0.0 && systematic_correlation_s <= 600.0))
    return "systematic_correlation: must be in [0, 600]";
  if (!(std::isfinite(floor_sigma) && floor_sigma > 0.0 && floor_sigma < 1.0)) return "floor_sigma: must be in (0, 1)";
  return "";
}

EncoderNoiseModel::EncoderNoiseModel(const EncoderNoiseModelConfig& config) : config_(config) {
  const std::string problem = config_.validate();
  if (!problem.empty()) throw std::invalid_argument("EncoderNoiseModelConfig: " + problem);
}

Matrix6d EncoderNoiseModel::covariance(const Vector6d& increment, double interval_s, const EncoderCalibration& in_use,
                                       double onset_share) const {
  if (!increment.allFinite()) throw std::invalid_argument("EncoderNoiseModel: non-finite increment");
  if (!(std::isfinite(interval_s) && interval_s > 0.0))
    throw std::invalid_argument("EncoderNoiseModel: interval must be finite and > 0");
  const EncoderNoiseModelConfig& c = config_;
  const double b = c.nominal_wheelbase_m * in_use.wheelbase_scale;
  // The arc: signed length s and turn th; the wheels rolled s -+ th b / 2.
  const double s = std::copysign(std::hypot(increment[kIncX], increment[kIncY]), increment[kIncX]);
  const double th = increment[kIncYaw];
  const double left = s - 0.5 * th * b, right = s + 0.5 * th * b;

  // (a) White, per wheel: slip, a variance in proportion to the travel, and the counters'
  // quantisation (uniform over one tick at both ends of the interval).
  const double tick_m = c.ticks_per_revolution > 0 ? 2.0 * M_PI * c.wheel_radius_m / c.ticks_per_revolution : 0.0;
  const double quantisation = tick_m * tick_m / 6.0;
  const double slip = c.wheel_noise_per_sqrt_m * c.wheel_noise_per_sqrt_m;
  const double var_left = quantisation + slip * std::abs(left);
  const double var_right = quantisation + slip * std::abs(right);
  Eigen::Matrix2d arc;  // covariance of (s, th)
  arc << 0.25 * (var_left + var_right), 0.5 * (var_right - var_left) / b,  //
      0.5 * (var_right - var_left) / b, (var_left + var_right) / (b * b);

  // (b) Systematic, one rank-one term per geometry factor, counted over its correlation time.
  const double n = std::max(1.0, c.systematic_correlation_s / interval_s);
  const double wheelbase = sigmaOr(in_use.wheelbase_scale_sigma, c.wheelbase_scale_sigma);
  const double ratio = sigmaOr(in_use.radius_ratio_sigma, c.radius_ratio_sigma);
  const double scale = sigmaOr(in_use.distance_scale_sigma, c.distance_scale_sigma);
  const double onset = sigmaOr(in_use.turn_onset_yaw_sigma, c.turn_onset_sigma_rad);
  for (const Eigen::Vector2d& e : {Eigen::Vector2d(0.0, wheelbase * th),             // a wider wheelbase turns less
                                   Eigen::Vector2d(0.25 * ratio * th * b, ratio * s / b),  // one wheel larger: a curve
                                   Eigen::Vector2d(scale * s, scale * th),          // both larger: farther and more
                                   Eigen::Vector2d(0.0, onset * onset_share)})      // the casters' twist
    arc += n * e * e.transpose();

  // (s, th) -> (x, y, yaw) of the arc: x = s cos(th / 2), y = s sin(th / 2).
  Eigen::Matrix<double, 3, 2> J;
  J << std::cos(0.5 * th), -0.5 * s * std::sin(0.5 * th),  //
      std::sin(0.5 * th), 0.5 * s * std::cos(0.5 * th),    //
      0.0, 1.0;
  const Eigen::Matrix3d planar = J * arc * J.transpose();
  Matrix6d W = Matrix6d::Identity() * (c.floor_sigma * c.floor_sigma);
  const int axes[3] = {kIncX, kIncY, kIncYaw};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) W(axes[i], axes[j]) += planar(i, j);
  return W;
}

}  // namespace wheelchair_nav
