#pragma once
// The paper's offline step (V-A/B): the four EKF covariances estimated from the errors of the
// encoder and ICP increments against ground truth over the same intervals, split by motion
// type (translation / rotation) with the rule the filter applies online.
#include <string>
#include <vector>

#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// Three increments over one interval (between two registered clouds).
struct CalibrationSample {
  Vector6d encoder = Vector6d::Zero();  ///< eq. 7 from the wheel travels
  Vector6d icp = Vector6d::Zero();      ///< eqs. 3-4
  Vector6d truth = Vector6d::Zero();    ///< e.g. truthIncrement() from motion capture
  bool icp_valid = true;                ///< false: the registration failed; the sample counts for the encoder only
  /// The interval [s]; only used to find consecutive samples when options.window > 1.
  double t0 = 0.0, t1 = 0.0;
};

struct CovarianceCalibrationOptions {
  /// Applied to the encoder increment, as IncrementEkf does online, so that each matrix is
  /// estimated on the samples where the filter will use it.
  MotionTypeRule motion_rule;
  int min_samples = 30;  ///< per matrix; fewer throws
  /// Variance floors [m^2] for x y z and [rad^2] for roll pitch yaw: the estimate is raised to
  /// at least diag(floors) in every direction, so that error components that are exactly zero
  /// (eq. 7 predicts z = roll = pitch = 0, as does a planar truth) still give a positive
  /// definite matrix.
  double translation_variance_floor = 1e-8;  // (0.1 mm)^2
  double rotation_variance_floor = 1e-8;     // (0.1 mrad)^2
  /// false: covariance about the mean error (the bias is reported apart).
  /// true: mean square error E[e e^T], so a bias the filter cannot model is counted as noise.
  bool include_bias = false;
  /// > 1: consecutive samples (t1 of one == t0 of the next) of one motion type are composed
  /// over windows of this many and the covariances divided by it (independent per-increment
  /// errors add up over a window). Errors that do not grow with the interval, such as the
  /// motion capture's own noise, then weigh 1/window as much; a bias grows with the window,
  /// so with include_bias it counts window times as much as per increment: the drift a
  /// per-increment filter must be told about to keep the encoders' systematic error out.
  int window = 1;

  /// "" when valid, else "name: why".
  std::string validate() const;
};

/// Sample count and mean error (increment - truth: the bias) behind one matrix.
struct ErrorSummary {
  int samples = 0;
  Vector6d mean_error = Vector6d::Zero();
};

struct CovarianceCalibration {
  MotionCovariances covariances;
  ErrorSummary encoder_translation, encoder_rotation, icp_translation, icp_rotation;
  int skipped_nonfinite = 0;  ///< samples (or their ICP part) dropped for NaN / inf
};

/// Estimates the four matrices. Errors are increment - truth component-wise with wrapped
/// angles (the innovation the filter forms). Covariances are unbiased sample covariances
/// (n - 1) unless options.include_bias. Throws std::invalid_argument on invalid options and
/// std::runtime_error naming the matrix when it has fewer than options.min_samples samples.
CovarianceCalibration calibrateMotionCovariances(const std::vector<CalibrationSample>& samples,
                                                 const CovarianceCalibrationOptions& options = {});

/// The ground-truth increment from t0 to t1, in the base frame at t0, from a planar trajectory
/// (z = roll = pitch = 0) interpolated between samples as interpolatePose() does.
/// Throws std::invalid_argument when the trajectory has fewer than 2 samples, is not finite or
/// not time-ordered, or t0 / t1 lie outside its span.
Vector6d truthIncrement(const std::vector<StampedPose2D>& truth, double t0, double t1);

/// truthIncrement() between consecutive stamps: element k is from stamps[k] to stamps[k + 1]
/// (empty for fewer than 2 stamps). Same errors.
std::vector<Vector6d> truthIncrements(const std::vector<StampedPose2D>& truth, const std::vector<double>& stamps);

}  // namespace wheelchair_nav
