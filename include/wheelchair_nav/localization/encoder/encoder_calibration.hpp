#pragma once
// The chair's systematic encoder errors as UMBmark names them (Borenstein & Feng): type A, the
// effective wheelbase differing from the nominal one, and type B, unequal wheel radii. The
// odometry integrates with the nominal geometry; an increment it produced can be re-read as
// the wheel travels that made it and integrated again with the effective geometry, so the
// same calibration serves the encoder odometry and the EKF's prediction.
#include <string>

#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// The paper chair's nominal wheel geometry [m] (config/chairs/paper.yaml says the same; a
/// gtest checks it): the defaults of every struct that carries it. The nodes take it from the
/// chair profile.
constexpr double kNominalWheelRadiusM = 0.17;
constexpr double kNominalWheelbaseM = 0.56;
/// The nominal wheelbases accepted [m], by the chair profile and the encoder models alike.
constexpr double kMinWheelbaseM = 0.1, kMaxWheelbaseM = 3.0;
inline bool plausibleWheelbase(double wheelbase_m) {
  return wheelbase_m >= kMinWheelbaseM && wheelbase_m <= kMaxWheelbaseM;  // false for NaN
}

/// Effective / nominal factors (1, 1, 1: the nominal chair).
struct EncoderCalibration {
  double wheelbase_scale = 1.0;     ///< effective wheelbase / nominal (type A)
  double left_radius_scale = 1.0;   ///< effective left radius / nominal
  double right_radius_scale = 1.0;  ///< effective right radius / nominal
  /// Extra turn [rad] the casters give at each turn on the spot, signed as the turn (positive:
  /// the chair turns more than its wheels say), spread over TurnOnsetTracker's onset.
  double turn_onset_yaw_rad = 0.0;
  // One-sigma uncertainties of the estimate (0: not estimated, e.g. the nominal chair).
  double wheelbase_scale_sigma = 0.0;
  double radius_ratio_sigma = 0.0;
  double distance_scale_sigma = 0.0;
  double turn_onset_yaw_sigma = 0.0;

  /// Right over left effective radius (type B; 1: equal wheels).
  double radiusRatio() const { return right_radius_scale / left_radius_scale; }
  /// Mean radius scale: effective distance / nominal distance on a straight line.
  double distanceScale() const { return 0.5 * (left_radius_scale + right_radius_scale); }
  bool isNominal() const {
    return wheelbase_scale == 1.0 && left_radius_scale == 1.0 && right_radius_scale == 1.0 && turn_onset_yaw_rad == 0.0;
  }
  /// "" when every factor is finite and within [0.5, 2], the onset turn within +-0.2 rad and
  /// every sigma finite and >= 0, else "name: why".
  std::string validate() const;
};

/// One line for logs: the factors (wheelbase scale, radius ratio, distance scale, turn-onset
/// twist in deg), each with its sigma.
std::string describeCalibration(const EncoderCalibration& c);

/// Wheel travels [m, nominal radius] that give `planar` (x, y, yaw) on the arc model with the
/// nominal wheelbase: the inverse of arcIncrement for one constant-curvature interval.
struct WheelTravels {
  double left_m = 0.0;
  double right_m = 0.0;
};
WheelTravels wheelTravelsFromArc(const Pose2D& planar, double wheelbase_m);

/// The increment `nominal` (integrated with `assumed`, usually the nominal chair) re-integrated
/// with `actual`: the same wheel travels on the corrected geometry, and the onset turns'
/// difference times the increment's turn-onset share (TurnOnsetTracker). z, roll and pitch are kept.
Vector6d recalibrateIncrement(const Vector6d& nominal, double nominal_wheelbase_m, const EncoderCalibration& assumed,
                              const EncoderCalibration& actual, double onset_share = 0.0);

}  // namespace wheelchair_nav
