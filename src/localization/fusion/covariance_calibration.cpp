#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"

namespace wheelchair_nav {
namespace {

/// Errors of one matrix, summarised once all are collected.
struct ErrorSet {
  std::vector<Vector6d> errors;

  ErrorSummary summary() const {
    ErrorSummary s;
    s.samples = static_cast<int>(errors.size());
    for (const Vector6d& e : errors) s.mean_error += e;
    if (s.samples > 0) s.mean_error /= s.samples;
    return s;
  }

  Matrix6d covariance(const Vector6d& mean, bool include_bias) const {
    Matrix6d c = Matrix6d::Zero();
    const Vector6d centre = include_bias ? Vector6d::Zero() : mean;
    for (const Vector6d& e : errors) c += (e - centre) * (e - centre).transpose();
    const double n = static_cast<double>(errors.size());
    return c / (include_bias ? n : n - 1.0);
  }
};

/// Raises c to at least diag(floor) in every direction: in units of the floor
/// (D^-1 c D^-1, D = sqrt(floor)) its eigenvalues are clamped at 1. Directions already above
/// the floor keep their variance.
Matrix6d applyFloor(const Matrix6d& c, const Vector6d& floor) {
  const Vector6d d = floor.cwiseSqrt();
  const Matrix6d scaled = d.cwiseInverse().asDiagonal() * c * d.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (scaled + scaled.transpose()));
  const Matrix6d clamped =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(1.0).asDiagonal() * eig.eigenvectors().transpose();
  Matrix6d out = d.asDiagonal() * clamped * d.asDiagonal();
  return 0.5 * (out + out.transpose());
}

/// Throws unless truth is usable for interpolation.
void checkTruth(const std::vector<StampedPose2D>& truth) {
  if (truth.size() < 2) throw std::invalid_argument("truth trajectory: need at least 2 samples");
  for (size_t i = 0; i < truth.size(); ++i) {
    const StampedPose2D& s = truth[i];
    if (!(std::isfinite(s.t) && std::isfinite(s.pose.x) && std::isfinite(s.pose.y) && std::isfinite(s.pose.yaw)))
      throw std::invalid_argument("truth trajectory: sample " + std::to_string(i) + " is not finite");
    if (i > 0 && s.t < truth[i - 1].t)
      throw std::invalid_argument("truth trajectory: sample " + std::to_string(i) + " is earlier than the one before");
  }
}

/// The truth pose at t (checked trajectory).
Pose2D truthAt(const std::vector<StampedPose2D>& truth, double t) {
  if (!(t >= truth.front().t && t <= truth.back().t))
    throw std::invalid_argument("truth trajectory: stamp " + std::to_string(t) + " outside [" +
                                std::to_string(truth.front().t) + ", " + std::to_string(truth.back().t) + "]");
  auto after = std::lower_bound(truth.begin(), truth.end(), t,
                                [](const StampedPose2D& s, double stamp) { return s.t < stamp; });
  if (after == truth.begin()) return after->pose;
  return interpolatePose(*(after - 1), *after, t);
}

}  // namespace

std::string CovarianceCalibrationOptions::validate() const {
  const std::string rule = motion_rule.validate();
  if (!rule.empty()) return "motion_rule." + rule;
  if (min_samples < 2) return "min_samples: must be >= 2";
  if (window < 1) return "window: must be >= 1";
  if (!(std::isfinite(translation_variance_floor) && translation_variance_floor > 0))
    return "translation_variance_floor: must be finite and > 0";
  if (!(std::isfinite(rotation_variance_floor) && rotation_variance_floor > 0))
    return "rotation_variance_floor: must be finite and > 0";
  return "";
}

CovarianceCalibration calibrateMotionCovariances(const std::vector<CalibrationSample>& samples,
                                                 const CovarianceCalibrationOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("CovarianceCalibrationOptions: " + problem);

  CovarianceCalibration result;
  ErrorSet encoder_translation, encoder_rotation, icp_translation, icp_rotation;
  // A window being composed: the increments of its samples, all of one motion type.
  Eigen::Isometry3d encoder_sum = Eigen::Isometry3d::Identity(), icp_sum = encoder_sum, truth_sum = encoder_sum;
  int in_window = 0;
  bool window_icp_valid = true;
  MotionType window_motion = MotionType::kTranslation;
  double window_end = 0.0;
  auto close_window = [&]() {
    if (in_window == options.window) {
      const bool rotation = window_motion == MotionType::kRotation;
      const Vector6d truth = incrementFromIsometry(truth_sum);
      (rotation ? encoder_rotation : encoder_translation)
          .errors.push_back(incrementDifference(incrementFromIsometry(encoder_sum), truth));
      if (window_icp_valid)
        (rotation ? icp_rotation : icp_translation).errors.push_back(incrementDifference(incrementFromIsometry(icp_sum), truth));
    }
    encoder_sum = icp_sum = truth_sum = Eigen::Isometry3d::Identity();
    in_window = 0;
    window_icp_valid = true;
  };
  for (const CalibrationSample& s : samples) {
    if (!s.encoder.allFinite() || !s.truth.allFinite()) {
      ++result.skipped_nonfinite;
      close_window();
      continue;
    }
    const MotionType motion = options.motion_rule.classify(s.encoder);
    bool icp_valid = s.icp_valid;
    if (icp_valid && !s.icp.allFinite()) {
      ++result.skipped_nonfinite;
      icp_valid = false;
    }
    if (in_window > 0 && (motion != window_motion || s.t0 != window_end)) close_window();
    window_motion = motion;
    window_end = s.t1;
    encoder_sum = encoder_sum * isometryFromIncrement(s.encoder);
    truth_sum = truth_sum * isometryFromIncrement(s.truth);
    if (icp_valid) icp_sum = icp_sum * isometryFromIncrement(s.icp);
    window_icp_valid = window_icp_valid && icp_valid;
    if (++in_window == options.window) close_window();
  }

  Vector6d floor;
  floor << Eigen::Vector3d::Constant(options.translation_variance_floor),
      Eigen::Vector3d::Constant(options.rotation_variance_floor);
  auto estimate = [&](const ErrorSet& set, const char* name, ErrorSummary* summary, Matrix6d* covariance) {
    *summary = set.summary();
    if (summary->samples < options.min_samples)
      throw std::runtime_error(std::string("calibrateMotionCovariances: ") + name + ": " +
                               std::to_string(summary->samples) + " samples, need at least " +
                               std::to_string(options.min_samples));
    *covariance = applyFloor(set.covariance(summary->mean_error, options.include_bias) / options.window, floor);
    summary->mean_error /= options.window;  // per increment
  };
  MotionCovariances& c = result.covariances;
  estimate(encoder_translation, "encoder_translation", &result.encoder_translation, &c.encoder_translation);
  estimate(encoder_rotation, "encoder_rotation", &result.encoder_rotation, &c.encoder_rotation);
  estimate(icp_translation, "icp_translation", &result.icp_translation, &c.icp_translation);
  estimate(icp_rotation, "icp_rotation", &result.icp_rotation, &c.icp_rotation);
  return result;
}

Vector6d truthIncrement(const std::vector<StampedPose2D>& truth, double t0, double t1) {
  checkTruth(truth);
  return incrementFromPose2D(truthAt(truth, t0).inverse() * truthAt(truth, t1));
}

std::vector<Vector6d> truthIncrements(const std::vector<StampedPose2D>& truth, const std::vector<double>& stamps) {
  std::vector<Vector6d> out;
  if (stamps.size() < 2) return out;
  checkTruth(truth);
  out.reserve(stamps.size() - 1);
  Pose2D previous = truthAt(truth, stamps.front());
  for (size_t k = 1; k < stamps.size(); ++k) {
    const Pose2D current = truthAt(truth, stamps[k]);
    out.push_back(incrementFromPose2D(previous.inverse() * current));
    previous = current;
  }
  return out;
}

}  // namespace wheelchair_nav
