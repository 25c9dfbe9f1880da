#pragma once
// The paper's four noise covariances (V-A: encoder W and ICP V, apart for translation and
// rotation), the rule that tells the two motions apart, and their YAML file.
#include <map>
#include <string>

#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {

/// Which pair of covariances applies (paper V-A: translation and rotation are estimated apart,
/// because the encoders are far worse while turning).
enum class MotionType { kTranslation, kRotation };

/// "translation" | "rotation" (the IncrementFusion message's `motion`).
const char* motionTypeName(MotionType motion);

/// Classifies an increment: a rotation when it turns more than `rotation_threshold_rad_per_m`
/// per metre travelled plus a floor,
///   |dyaw| > rotation_threshold_rad_per_m * |(dx, dy, dz)| + min_rotation_rad,
/// i.e. arcs tighter than radius 1 / rotation_threshold_rad_per_m. The floor keeps encoder
/// quantisation (about 0.5 mrad of yaw per tick of wheel difference) and a standing chair from
/// counting as turning.
struct MotionTypeRule {
  double rotation_threshold_rad_per_m = 1.0;
  double min_rotation_rad = 1e-3;

  MotionType classify(const Vector6d& increment) const;
  /// "" when valid, else "name: why".
  std::string validate() const;
};

/// Diagonal covariance from standard deviations (x y z [m], roll pitch yaw [rad]).
inline Matrix6d covarianceFromSigmas(double x, double y, double z, double roll, double pitch, double yaw) {
  Vector6d sigma;
  sigma << x, y, z, roll, pitch, yaw;
  return sigma.cwiseProduct(sigma).asDiagonal();
}

/// The four noise covariances of the paper (V-A), in increment order x y z roll pitch yaw
/// [m^2, rad^2] per increment at the Kinect's 30 Hz (0.5 m/s and 1 rad/s give 17 mm and 33 mrad
/// steps); increments over longer intervals need matrices calibrated at that rate.
/// The defaults are guesses for an uncalibrated chair, to be replaced by the offline
/// calibration (covariance_calibration.hpp): the encoders are good along a straight line and
/// poor in yaw while turning (casters, slip), as the paper found; eq. 7 predicts z = roll =
/// pitch = 0, which the flat floor nearly keeps. ICP is about equally good in both motions.
struct MotionCovariances {
  Matrix6d encoder_translation = covarianceFromSigmas(0.001, 0.001, 0.001, 0.002, 0.002, 0.002);
  Matrix6d encoder_rotation = covarianceFromSigmas(0.002, 0.002, 0.001, 0.002, 0.002, 0.010);
  Matrix6d icp_translation = covarianceFromSigmas(0.003, 0.003, 0.003, 0.003, 0.003, 0.003);
  Matrix6d icp_rotation = covarianceFromSigmas(0.004, 0.004, 0.003, 0.003, 0.003, 0.003);

  /// W (encoder) and V (ICP) for a motion type.
  const Matrix6d& encoder(MotionType motion) const;
  const Matrix6d& icp(MotionType motion) const;
  /// "" when all four are finite, symmetric and positive definite, else "name: why".
  std::string validate() const;
};

/// Free-form provenance stored with the matrices (date, bag, sample counts, ...).
using CovarianceMetadata = std::map<std::string, std::string>;

/// Reads a YAML map with keys encoder_translation, encoder_rotation, icp_translation,
/// icp_rotation (each a list of 36 numbers, row-major 6x6) and an optional `metadata` map of
/// scalars. Throws std::runtime_error naming the file and the key (missing, unknown, not 36
/// finite numbers, not symmetric positive definite).
MotionCovariances loadMotionCovariancesYaml(const std::string& path, CovarianceMetadata* metadata = nullptr);
/// Writes the format above with full double precision; throws std::runtime_error naming the
/// file when it cannot be written or the matrices fail validate().
void saveMotionCovariancesYaml(const std::string& path, const MotionCovariances& covariances,
                               const CovarianceMetadata& metadata = {});

}  // namespace wheelchair_nav
