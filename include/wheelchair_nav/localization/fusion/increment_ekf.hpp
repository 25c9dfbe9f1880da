#pragma once
// The paper's EKF on local increments (Mashali et al., III-B-2, eqs. 5-8): the encoder
// increment (eq. 7) is the prediction, the ICP increment (eqs. 3-4) the measurement, and the
// state is the increment itself, so "the previous state has no effect on the current one".
// Added to the paper: gating of bad registrations (the encoder prediction then stands, the
// paper's worst case) and fusing only the directions a degenerate scene constrains.
#include <array>
#include <deque>
#include <limits>
#include <string>

#include "wheelchair_nav/common/chi_square.hpp"
#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/fusion/measured_subspace.hpp"
#include "wheelchair_nav/localization/fusion/motion_covariances.hpp"

namespace wheelchair_nav {

/// Where the ICP measurement covariance V comes from.
///  kCalibrated:   the calibrated icp_translation / icp_rotation matrix (the paper).
///  kRegistration: the registration's own covariance times registration_covariance_scale
///                 (it follows the scene, but Hessian-based covariances are optimistic).
///  kMax:          the smallest matrix at least as large as both in every direction (both
///                 clamped in their common generalised eigenbasis), so that the filter never
///                 trusts ICP more than either the calibration or the registration says.
enum class MeasurementCovarianceSource { kCalibrated, kRegistration, kMax };

/// "calibrated" | "registration" | "max".
const char* measurementCovarianceSourceName(MeasurementCovarianceSource source);
/// False (and *out untouched) for any other name.
bool parseMeasurementCovarianceSource(const std::string& name, MeasurementCovarianceSource* out);

struct IncrementEkfConfig {
  MotionCovariances covariances;
  MotionTypeRule motion_rule;
  MeasurementCovarianceSource measurement_covariance = MeasurementCovarianceSource::kCalibrated;
  double registration_covariance_scale = 1.0;
  // Gates: a registration failing one is not used and the encoder prediction stands.
  double min_inlier_ratio = 0.3;   ///< inlier correspondences / source points
  double max_fitness = 2.5e-3;     ///< mean squared inlier residual [m^2] (5 cm rms); +inf disables
  bool mahalanobis_gate = true;
  double gate_probability = 0.999; ///< chi-square quantile of the innovation's squared Mahalanobis distance
  /// Information-matrix eigenvalues below this fraction of the largest mark unconstrained
  /// directions (translations [m] and rotations [rad] mix in one matrix, so this is a tuning
  /// value, not a physical one); 0 fuses every direction with a positive eigenvalue.
  double degeneracy_threshold = 1e-2;
  FusedDirections fused_directions = FusedDirections::kAll;
  /// The interval [s] the encoder covariances W are for (one 30 Hz frame): an increment over
  /// a longer interval (frames dropped) gets W times its length in intervals, so that a gap
  /// does not make the encoders look more certain than they are.
  double covariance_interval_s = 1.0 / 30.0;
  /// After this many registrations in a row that pass every quality gate but fail the
  /// Mahalanobis gate, the encoders are the suspect (a slipping wheel, a stuck counter), not
  /// ICP: the prediction's covariance is then inflated by the fading factor d^2 / m that makes
  /// the innovation consistent, and ICP corrects the encoders until an innovation meets the
  /// gate again. 0: never (every such registration is rejected, the paper's behaviour).
  int encoder_suspect_after = 4;
  /// Covariance matching (Mehra): the calibrated W and V set the shape of the innovation
  /// covariance S, the innovations its level. Per motion type and per number m of constrained
  /// directions, the median squared Mahalanobis distance of the last adaptive_window
  /// registrations that passed the quality gates (whatever the Mahalanobis gate said), over the
  /// chi-square median for m dof, scales W and V alike: the gain is unchanged, the gate and the
  /// reported covariances become consistent. Per m because the level is wrong by how much
  /// depends on what a view fixes: a floor alone fixes the height, roll and pitch, where
  /// covariances fitted to full-rank views are far too large. A rank with fewer than
  /// adaptive_min_samples samples takes the full rank's level.
  bool adaptive_noise = false;
  int adaptive_window = 300;
  int adaptive_min_samples = 30;  ///< fewer samples: scale 1
  double adaptive_max_scale = 100.0;  ///< the scale stays within [1 / this, this]

  /// "" when valid, else "name: why".
  std::string validate() const;
};

/// One registration as the fusion needs it (msg/IcpIncrement.msg): the base-frame increment
/// from ICP and the registration's own quality figures, all in increment order.
struct IcpMeasurement {
  Vector6d increment = Vector6d::Zero();
  bool converged = false;
  double inlier_ratio = 0.0;
  double fitness = 0.0;  ///< mean squared inlier residual [m^2]
  bool has_covariance = false;
  Matrix6d covariance = Matrix6d::Zero();  ///< needed by kRegistration and kMax
  bool has_information = false;
  Matrix6d information = Matrix6d::Zero();  ///< the Hessian J^T J; without it all 6 directions are fused
};

/// The outcome of one step (msg/IncrementFusion.msg).
struct FusionResult {
  Vector6d increment = Vector6d::Zero();   ///< fused, or the encoder prediction when rejected
  Matrix6d covariance = Matrix6d::Zero();  ///< of `increment`
  bool icp_used = false;
  std::string rejection;  ///< why the ICP increment was not used; "" when it was
  double mahalanobis2 = std::numeric_limits<double>::quiet_NaN();  ///< of the innovation; NaN if not reached
  int constrained_directions = 0;  ///< fused directions (6 = all); 0 if not reached
  /// Per increment axis (x y z roll pitch yaw), the part of it inside the measured subspace:
  /// 1 when ICP measured that axis, 0 when it did not (or the update was not reached).
  Vector6d constrained_fraction = Vector6d::Zero();
  /// For x (the distance) and yaw (the turn), when the ICP increment was used: the axis as the
  /// registration sees it with the prediction silent on that axis alone
  /// (observeAxisWithoutItsPrediction), and its sigma (+inf: the registration leaves it free;
  /// the other axes stay 0 / +inf). What the self-calibration may learn from.
  Vector6d axis_alone = Vector6d::Zero();
  Vector6d axis_alone_sigma = Vector6d::Constant(std::numeric_limits<double>::infinity());
  MotionType motion = MotionType::kTranslation;
  /// The encoders disagreed with ICP for encoder_suspect_after registrations in a row: the
  /// prediction's covariance was inflated by prediction_inflation for this update.
  bool encoders_suspect = false;
  double prediction_inflation = 1.0;
  int disagreements = 0;  ///< registrations in a row (this one included) beyond the Mahalanobis gate
  double noise_scale = 1.0;  ///< the covariance-matching scale applied to W and V (adaptive_noise)
};


class IncrementEkf {
 public:
  /// Throws std::invalid_argument with config.validate()'s message.
  explicit IncrementEkf(const IncrementEkfConfig& config = IncrementEkfConfig());

  const IncrementEkfConfig& config() const { return config_; }

  /// Prediction (eqs. 6-7): S^ = the encoder increment (eq. 7, computed by the caller from the
  /// wheel travels), P^ = F P F^T + W with W chosen by the increment's motion type.
  /// The result is the encoder-only estimate (rejection "prediction only").
  /// Throws std::invalid_argument on a non-finite increment.
  /// `intervals` (>= 1): the increment's length in covariance intervals (W is scaled by it).
  FusionResult predict(const Vector6d& encoder_increment, double intervals = 1.0);
  /// The same with W given for this increment (EncoderNoiseModel) instead of the calibrated
  /// matrix of its motion type; the motion type still chooses the covariance-matching level.
  /// Throws std::invalid_argument on a non-finite increment or covariance.
  FusionResult predictWith(const Vector6d& encoder_increment, const Matrix6d& encoder_covariance);

  /// Update (eq. 8) of the last prediction with an ICP increment, or the prediction unchanged
  /// when a gate rejects it. Consumes the prediction: throws std::logic_error without one.
  FusionResult update(const IcpMeasurement& icp);

  /// predict() then update().
  FusionResult fuse(const Vector6d& encoder_increment, const IcpMeasurement& icp, double intervals = 1.0);

  /// The latest estimate: the posterior after update(), the prediction after predict().
  const Vector6d& state() const { return state_; }
  const Matrix6d& covariance() const { return covariance_; }
  bool hasPrediction() const { return has_prediction_; }

  /// The covariance-matching scale now in use for a motion type and a registration
  /// constraining `directions` of the fused axes (1 without adaptive_noise); by default the full rank.
  double noiseScaleFor(MotionType motion, int directions = 0) const {
    return noiseScale(motion, directions > 0 ? directions : full_rank_);
  }

  /// Back to no estimate (zero state and covariance, no pending prediction, no disagreement,
  /// no adaptive-scale samples): as constructed.
  void reset();

 private:
  /// Fills *V for this measurement; returns "" or why V cannot be formed.
  std::string measurementCovariance(const IcpMeasurement& icp, MotionType motion, Matrix6d* V) const;

  IncrementEkfConfig config_;
  Vector6d state_ = Vector6d::Zero();
  Matrix6d covariance_ = Matrix6d::Zero();
  bool has_prediction_ = false;
  Vector6d predicted_state_ = Vector6d::Zero();
  Matrix6d predicted_covariance_ = Matrix6d::Zero();
  MotionType predicted_motion_ = MotionType::kTranslation;
  int disagreements_ = 0;
  /// Raw squared Mahalanobis distances of recent registrations, per motion type and per
  /// number of constrained directions (index m, 1..6).
  std::array<std::array<std::deque<double>, 7>, 2> recent_d2_;
  /// The level for one motion type and rank from its own window, else from the full rank's.
  double noiseScale(MotionType motion, int directions) const;
  /// recent_d2_'s median over the chi-square median, or 0 with too few samples.
  double windowScale(MotionType motion, int directions) const;
  int full_rank_ = 6;  ///< fused axes: 6, or 3 when planar
  std::array<double, 7> chi2_median_{};  ///< chi-square median for m dof, index m
};

}  // namespace wheelchair_nav
