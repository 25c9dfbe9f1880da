#pragma once
// The whole odometry pipeline run over a recording, frame by frame, with nothing dropped
// (the paper's offline processing, V-A/B): encoder odometry, ICP odometry seeded by it, the
// EKF correction; the same core classes the nodelets wrap. The offline calibration tool
// uses it to search the ICP parameters and to collect the increments for the covariances,
// and to learn the chair's encoder calibration from a bag without ground truth.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/localization/encoder/encoder_self_calibration.hpp"
#include "wheelchair_nav/localization/icp/icp_config.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"
#include "wheelchair_nav/evaluation/recorded_run.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"

namespace wheelchair_nav {

struct OfflineOdometryOptions {
  size_t first_frame = 0;
  size_t max_frames = 0;  ///< 0: every frame from first_frame on
  /// The EKF's encoder model (OdometryCorrector): by default the odometry's increments as they
  /// are, no learning. With self_calibrate, its `odometry` must be the calibration the encoder
  /// odometry integrates with (encoder_config.calibration) and learning.nominal_wheelbase_m its
  /// nominal wheelbase (encoder_config.wheelbase_m), as the chair profile gives both.
  EncoderModelConfig encoder_model;
};

/// What the self-calibration saw over a run (all zero when not learning).
struct OfflineSelfCalibrationStats {
  size_t taken = 0;                  ///< observations taken into a window
  size_t observations = 0;           ///< in the turn (yaw) fit
  size_t distance_observations = 0;  ///< in the distance fit
  size_t outliers = 0;               ///< in windows dropped as outliers
  double turning_rad = 0.0;          ///< turning seen by ICP in the turn fit
  double straight_m = 0.0;           ///< straight driving seen by ICP in the distance fit
  bool distance_fitted = false;      ///< false: the distance scale is the assumed one
  bool converged = false;
  /// The estimate at the end of the run, converged or not (the assumed geometry until solvable).
  EncoderCalibration estimate;
  /// Why increments were not learned from (CorrectionStep::learning.refusal), with counts.
  std::map<std::string, size_t> refusals;
};

/// What happened to one increment, for diagnosing a room or a chair (calibrate_from_bag
/// --steps-csv): which figures the registration constrained and what the filter made of it.
struct OfflineStepTrace {
  double t0 = 0.0, t1 = 0.0;
  bool registered = false, icp_used = false, learned = false;
  int constrained_directions = 0;
  Vector6d constrained_fraction = Vector6d::Zero();  ///< FusionResult::constrained_fraction
  Vector6d axis_alone_sigma = Vector6d::Constant(std::numeric_limits<double>::infinity());  ///< FusionResult's
  Vector6d encoder = Vector6d::Zero(), icp = Vector6d::Zero(), fused = Vector6d::Zero();
  std::optional<Vector6d> truth;                     ///< when the run's truth covers the interval
  double wheelbase_scale_in_use = 1.0;              ///< the encoder model the prediction used
  double mahalanobis2 = 0.0, noise_scale = 1.0;     ///< FusionResult's (NIS = mahalanobis2 / constrained)
};

struct OfflineOdometryResult {
  /// At the stamps of the frames with an increment (the first frame starts all three): the
  /// encoder odometry, the ICP increments alone composed, and the EKF-corrected pose.
  std::vector<StampedPose2D> encoder, icp_only, fused;
  /// One per increment; truth filled when the run has ground truth covering the interval.
  std::vector<CalibrationSample> samples;
  std::vector<OfflineStepTrace> steps;  ///< one per increment placed
  int frames = 0;      ///< frames processed
  int frozen_frames = 0;  ///< frames refused as identical to the previous one (FrozenFrameGate), not processed
  int registered = 0;  ///< converged registrations
  int fused_icp = 0;   ///< increments the EKF used (not rejected by a gate)
  std::vector<double> icp_ms;  ///< per frame: depth to cloud, preprocessing and registration
  /// With options.encoder_model.self_calibrate: the learned calibration at the end of the run
  /// (of its last pass when time jumped back), when the learning converged.
  std::optional<EncoderCalibration> self_calibration;
  OfflineSelfCalibrationStats self_calibration_stats;
};

/// Throws std::invalid_argument for invalid configs or a run without encoders or frames.
OfflineOdometryResult runOfflineOdometry(const RecordedRun& run, const EncoderOdometryConfig& encoder_config,
                                         const IcpConfig& icp_config, const IncrementEkfConfig& ekf_config,
                                         const OfflineOdometryOptions& options = {});

/// The figures of a self-calibration's state (estimate() whether converged or not).
OfflineSelfCalibrationStats selfCalibrationStats(const EncoderSelfCalibration& calibration);

/// The motion-capture counterpart of the self-calibration: the same estimator fed with the
/// samples' encoder increments (integrated with `assumed`) and their TRUE increments, every
/// figure observable; consecutive samples (t0 == the previous t1) are learned as one stretch.
/// Throws std::invalid_argument for an invalid config or `assumed`.
EncoderSelfCalibration fitCalibrationToTruth(const std::vector<CalibrationSample>& samples,
                                             const EncoderSelfCalibrationConfig& config,
                                             const EncoderCalibration& assumed = EncoderCalibration());

/// Errors of an offline result's trajectories against the run's truth.
struct OfflineEvaluation {
  TrajectoryErrors encoder, icp_only, fused;
};
/// Throws std::invalid_argument when the run has no truth covering the result.
OfflineEvaluation evaluateOffline(const RecordedRun& run, const OfflineOdometryResult& result);

}  // namespace wheelchair_nav
