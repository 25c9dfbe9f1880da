#pragma once
// The whole odometry pipeline run over a recording, frame by frame, with nothing dropped
// (the paper's offline processing, V-A/B): encoder odometry, ICP odometry seeded by it, the
// EKF correction; the same core classes the nodelets wrap. The offline calibration tool
// uses it to search the ICP parameters and to collect the increments for the covariances.
#include <vector>

#include "wheelchair_nav/core/covariance_calibration.hpp"
#include "wheelchair_nav/core/encoder_odometry.hpp"
#include "wheelchair_nav/core/icp_config.hpp"
#include "wheelchair_nav/core/increment_ekf.hpp"
#include "wheelchair_nav/core/recorded_run.hpp"
#include "wheelchair_nav/core/trajectory_metrics.hpp"

namespace wheelchair_nav {

struct OfflineOdometryOptions {
  size_t first_frame = 0;
  size_t max_frames = 0;  ///< 0: every frame from first_frame on
};

struct OfflineOdometryResult {
  /// At the stamps of the frames with an increment (the first frame starts all three): the
  /// encoder odometry, the ICP increments alone composed, and the EKF-corrected pose.
  std::vector<StampedPose2D> encoder, icp_only, fused;
  /// One per increment; truth filled when the run has ground truth covering the interval.
  std::vector<CalibrationSample> samples;
  int frames = 0;      ///< frames processed
  int registered = 0;  ///< converged registrations
  int fused_icp = 0;   ///< increments the EKF used (not rejected by a gate)
  std::vector<double> icp_ms;  ///< per frame: depth to cloud, preprocessing and registration
};

/// Throws std::invalid_argument for invalid configs or a run without encoders or frames.
OfflineOdometryResult runOfflineOdometry(const RecordedRun& run, const EncoderOdometryConfig& encoder_config,
                                         const IcpConfig& icp_config, const IncrementEkfConfig& ekf_config,
                                         const OfflineOdometryOptions& options = {});

/// Errors of an offline result's trajectories against the run's truth.
struct OfflineEvaluation {
  TrajectoryErrors encoder, icp_only, fused;
};
/// Throws std::invalid_argument when the run has no truth covering the result.
OfflineEvaluation evaluateOffline(const RecordedRun& run, const OfflineOdometryResult& result);

}  // namespace wheelchair_nav
