#pragma once
// The encoder covariance W of one increment from the chair's model, not from a fit against
// motion capture (issue 12, section 3): what the encoders cannot know is (a) the white noise of
// each wheel's travel (counter quantisation, slip growing with the travel) and (b) how well
// the geometry in use is known, the wheelbase scale, the radius ratio, the distance scale and
// the casters' onset turn, each with its one-sigma uncertainty: the self-calibration's estimate
// once it has one, the priors below for an uncalibrated chair until then.
//
// (b) is systematic: over a turn it adds up coherently, where a per-increment filter adds
// variances. Its per-increment share is therefore counted for the `systematic_correlation_s`
// it keeps its sign over (about one turn): n = correlation / interval increments of error e
// sum to n e, which n increments of variance n e^2 reproduce. Without that the filter would
// let a 5 % wheelbase error through a turn in 0.1 % steps, each well inside its gate.
#include <string>

#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/encoder/encoder_calibration.hpp"

namespace wheelchair_nav {

struct EncoderNoiseModelConfig {
  double nominal_wheelbase_m = kNominalWheelbaseM;  ///< the chair profile's
  double wheel_radius_m = kNominalWheelRadiusM;     ///< the chair profile's
  /// Counter resolution (the chair profile's; 0: unknown, no quantisation term).
  int ticks_per_revolution = 0;
  /// White travel noise of each wheel (slip, tyre deformation) [m per square-root metre
  /// rolled]: its variance grows with the travel, so that W does not depend on the frame rate.
  double wheel_noise_per_sqrt_m = 0.002;
  /// One-sigma priors of the geometry while it has no estimate of its own (an uncalibrated
  /// chair: the wheelbase is where the tyres touch the floor, known to a few per cent; the
  /// radii to their inflation).
  double wheelbase_scale_sigma = 0.05;
  double radius_ratio_sigma = 0.01;
  double distance_scale_sigma = 0.02;
  double turn_onset_sigma_rad = 0.035;
  /// How long [s] a systematic error keeps its sign (one turn of the square at 0.5 rad/s).
  double systematic_correlation_s = 3.0;
  /// Standard deviation [m, rad] added to every axis: eq. 7 says z = roll = pitch = 0 and no
  /// sideways slip, which a real floor keeps only nearly (and W stays positive definite).
  double floor_sigma = 1e-4;

  /// "" when valid, else "name: why".
  std::string validate() const;
};

class EncoderNoiseModel {
 public:
  /// Throws std::invalid_argument with config.validate()'s message.
  explicit EncoderNoiseModel(const EncoderNoiseModelConfig& config = EncoderNoiseModelConfig());

  const EncoderNoiseModelConfig& config() const { return config_; }

  /// W for `increment` (the prediction, on the geometry `in_use`) over `interval_s` seconds,
  /// `onset_share` of a caster onset falling in it (TurnOnsetTracker::share). A sigma of 0 in
  /// `in_use` (not estimated) takes the prior. Throws std::invalid_argument on a non-finite
  /// increment or an interval that is not > 0.
  Matrix6d covariance(const Vector6d& increment, double interval_s, const EncoderCalibration& in_use,
                      double onset_share = 0.0) const;

 private:
  EncoderNoiseModelConfig config_;
};

}  // namespace wheelchair_nav
