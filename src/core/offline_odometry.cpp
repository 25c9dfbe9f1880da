#include "wheelchair_nav/core/offline_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "wheelchair_nav/core/base_frame_icp_odometry.hpp"
#include "wheelchair_nav/core/odometry_corrector.hpp"
#include "wheelchair_nav/core/tum_rgbd_sequence.hpp"

namespace wheelchair_nav {
namespace {

/// The encoder odometry's trajectory, interpolated like tf between its samples.
class OdometryTimeline {
 public:
  OdometryTimeline(const std::vector<EncoderReading>& readings, const EncoderOdometryConfig& config) {
    EncoderOdometry odometry(config);
    for (const EncoderReading& r : readings) {
      const EncoderUpdate u = odometry.update(r.t, r.left_ticks, r.right_ticks, r.ticks_per_revolution);
      if (u == EncoderUpdate::kTimeJumpedBack) poses_.clear();  // a looped recording: keep the last pass
      if (odometry.initialized() && (poses_.empty() || r.t > poses_.back().t)) poses_.push_back({r.t, odometry.pose()});
    }
  }

  std::optional<Pose2D> at(double t) const {
    if (poses_.empty() || t < poses_.front().t || t > poses_.back().t) return std::nullopt;
    const auto after = std::lower_bound(poses_.begin(), poses_.end(), t,
                                        [](const StampedPose2D& s, double stamp) { return s.t < stamp; });
    if (after == poses_.begin()) return after->pose;
    return interpolatePose(*(after - 1), *after, t);
  }

 private:
  std::vector<StampedPose2D> poses_;
};

IcpMeasurement measurementOf(const BaseIncrement& inc) {
  IcpMeasurement m;
  m.increment = incrementFromIsometry(inc.increment);
  m.converged = inc.registration.converged;
  m.inlier_ratio = inc.registration.inlier_ratio;
  m.fitness = inc.registration.fitness;
  m.has_covariance = m.has_information = true;
  m.covariance = inc.covariance;
  m.information = inc.information;
  return m;
}

bool covers(const std::vector<StampedPose2D>& truth, double t0, double t1) {
  return truth.size() >= 2 && t0 >= truth.front().t && t1 <= truth.back().t;
}

}  // namespace

OfflineOdometryResult runOfflineOdometry(const RecordedRun& run, const EncoderOdometryConfig& encoder_config,
                                         const IcpConfig& icp_config, const IncrementEkfConfig& ekf_config,
                                         const OfflineOdometryOptions& options) {
  if (run.encoders.empty()) throw std::invalid_argument("runOfflineOdometry: the run has no encoder readings");
  if (run.frames.empty()) throw std::invalid_argument("runOfflineOdometry: the run has no depth frames");
  const std::string problem = encoder_config.validate();
  if (!problem.empty()) throw std::invalid_argument("EncoderOdometryConfig: " + problem);
  IcpConfig icp_with_intrinsics = icp_config;
  icp_with_intrinsics.preprocess.intrinsics = run.intrinsics;
  BaseFrameIcpOdometry icp(icp_with_intrinsics);
  OdometryCorrector corrector(ekf_config);
  const OdometryTimeline timeline(run.encoders, encoder_config);
  const OdometryLookup odom = [&timeline](double t) -> std::optional<Eigen::Isometry3d> {
    const std::optional<Pose2D> p = timeline.at(t);
    if (!p) return std::nullopt;
    return isometryFromPose2D(*p);
  };

  OfflineOdometryResult out;
  Eigen::Isometry3d icp_pose = Eigen::Isometry3d::Identity();
  const size_t end = options.max_frames == 0 ? run.frames.size()
                                             : std::min(run.frames.size(), options.first_frame + options.max_frames);
  for (size_t i = options.first_frame; i < end; ++i) {
    const RecordedDepthFrame& frame = run.frames[i];
    const std::optional<Eigen::Isometry3d> T_odom_base = odom(frame.t);
    const auto start = std::chrono::steady_clock::now();
    const BaseIncrement inc = icp.process(frame.t, depthImageToCloud(frame.depth, run.intrinsics), run.T_base_camera, T_odom_base);
    out.icp_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    ++out.frames;
    if (out.encoder.empty()) {
      // All three trajectories start at the odometry's pose at the first target.
      if (T_odom_base && icp.hasPrevious()) {
        icp_pose = *T_odom_base;
        const StampedPose2D start_pose{frame.t, planarProjection(*T_odom_base)};
        out.encoder.push_back(start_pose);
        out.icp_only.push_back(start_pose);
        out.fused.push_back(start_pose);
      }
      continue;
    }
    if (!inc.has_increment) continue;
    if (inc.registration.converged) ++out.registered;
    const CorrectionStep step = corrector.correct(inc.previous_stamp, inc.stamp, measurementOf(inc), odom);
    if (!step.placed) continue;
    if (step.fused.icp_used) ++out.fused_icp;
    icp_pose = icp_pose * inc.increment;
    out.encoder.push_back({frame.t, planarProjection(*odom(frame.t))});
    out.icp_only.push_back({frame.t, planarProjection(icp_pose)});
    out.fused.push_back({frame.t, planarProjection(corrector.pose())});

    CalibrationSample sample;
    sample.t0 = inc.previous_stamp;
    sample.t1 = inc.stamp;
    sample.encoder = step.encoder_increment;
    sample.icp = incrementFromIsometry(inc.increment);
    sample.icp_valid = inc.registration.converged;
    if (covers(run.truth, sample.t0, sample.t1)) {
      sample.truth = truthIncrement(run.truth, sample.t0, sample.t1);
      out.samples.push_back(sample);
    }
  }
  return out;
}

OfflineEvaluation evaluateOffline(const RecordedRun& run, const OfflineOdometryResult& result) {
  OfflineEvaluation e;
  e.encoder = evaluateTrajectory(run.truth, result.encoder).errors;
  e.icp_only = evaluateTrajectory(run.truth, result.icp_only).errors;
  e.fused = evaluateTrajectory(run.truth, result.fused).errors;
  return e;
}

}  // namespace wheelchair_nav
