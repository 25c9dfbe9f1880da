#include "wheelchair_nav/localization/offline_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "wheelchair_nav/localization/icp/base_frame_icp_odometry.hpp"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/frozen_frame_gate.hpp"
#include "wheelchair_nav/localization/encoder/turn_onset.hpp"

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
  const EncoderModelConfig& model = options.encoder_model;
  if (model.self_calibrate) {
    // The learning re-reads the odometry's increments as wheel travels: it must know the
    // geometry they were integrated with.
    const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
    const EncoderCalibration& a = model.odometry;
    const EncoderCalibration& b = encoder_config.calibration;
    if (!same(model.learning.nominal_wheelbase_m, encoder_config.wheelbase_m))
      throw std::invalid_argument("runOfflineOdometry: encoder_model.learning.nominal_wheelbase_m differs from the "
                                  "encoder odometry's wheelbase");
    if (!same(a.wheelbase_scale, b.wheelbase_scale) || !same(a.left_radius_scale, b.left_radius_scale) ||
        !same(a.right_radius_scale, b.right_radius_scale))
      throw std::invalid_argument("runOfflineOdometry: encoder_model.odometry differs from the calibration the "
                                  "encoder odometry integrates with");
  }
  OdometryCorrector corrector(ekf_config, model);
  const OdometryTimeline timeline(run.encoders, encoder_config);
  const OdometryLookup odom = [&timeline](double t) -> std::optional<Eigen::Isometry3d> {
    const std::optional<Pose2D> p = timeline.at(t);
    if (!p) return std::nullopt;
    return isometryFromPose2D(*p);
  };

  OfflineOdometryResult out;
  std::map<std::string, size_t> refusals;
  Eigen::Isometry3d icp_pose = Eigen::Isometry3d::Identity();
  FrozenFrameGate frozen_gate;
  const size_t end = options.max_frames == 0 ? run.frames.size()
                                             : std::min(run.frames.size(), options.first_frame + options.max_frames);
  for (size_t i = options.first_frame; i < end; ++i) {
    const RecordedDepthFrame& frame = run.frames[i];
    const std::optional<Eigen::Isometry3d> T_odom_base = odom(frame.t);
    const auto start = std::chrono::steady_clock::now();
    const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = depthImageToCloud(frame.depth, run.intrinsics);
    if (frozen_gate.repeatsPrevious(frame.depth, *cloud)) {  // as the nodelet: not registered, the encoders stand in
      ++out.frozen_frames;
      continue;
    }
    const BaseIncrement inc = icp.process(frame.t, cloud, run.T_base_camera, T_odom_base);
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
    if (!step.learning.refusal.empty()) ++refusals[step.learning.refusal];
    icp_pose = icp_pose * inc.increment;
    out.encoder.push_back({frame.t, planarProjection(*odom(frame.t))});
    out.icp_only.push_back({frame.t, planarProjection(icp_pose)});
    out.fused.push_back({frame.t, planarProjection(corrector.pose())});

    OfflineStepTrace trace;
    trace.t0 = inc.previous_stamp;
    trace.t1 = inc.stamp;
    trace.registered = inc.registration.converged;
    trace.icp_used = step.fused.icp_used;
    trace.learned = step.learning.learned;
    trace.constrained_directions = step.fused.constrained_directions;
    trace.constrained_fraction = step.fused.constrained_fraction;
    trace.axis_alone_sigma = step.fused.axis_alone_sigma;
    trace.encoder = step.encoder_increment;
    trace.icp = incrementFromIsometry(inc.increment);
    trace.fused = step.fused.increment;
    trace.wheelbase_scale_in_use = corrector.encoderModel().wheelbase_scale;
    trace.mahalanobis2 = step.fused.mahalanobis2;
    trace.noise_scale = step.fused.noise_scale;
    if (covers(run.truth, trace.t0, trace.t1)) trace.truth = truthIncrement(run.truth, trace.t0, trace.t1);
    out.steps.push_back(trace);

    if (trace.truth) {  // the calibration's sample: the trace's increments, the truth computed once
      CalibrationSample sample;
      sample.t0 = trace.t0;
      sample.t1 = trace.t1;
      sample.encoder = trace.encoder;
      sample.icp = trace.icp;
      sample.icp_valid = trace.registered;
      sample.truth = *trace.truth;
      out.samples.push_back(sample);
    }
  }
  if (const EncoderSelfCalibration* learned = corrector.selfCalibration()) {
    out.self_calibration_stats = selfCalibrationStats(*learned);
    out.self_calibration_stats.refusals = refusals;
    if (out.self_calibration_stats.converged) out.self_calibration = out.self_calibration_stats.estimate;
  }
  return out;
}

OfflineSelfCalibrationStats selfCalibrationStats(const EncoderSelfCalibration& calibration) {
  OfflineSelfCalibrationStats st;
  st.taken = calibration.taken();
  st.observations = calibration.observations();
  st.distance_observations = calibration.distanceObservations();
  st.outliers = calibration.outliers();
  st.turning_rad = calibration.turningRad();
  st.straight_m = calibration.distanceStraightM();
  st.distance_fitted = calibration.distanceFitted();
  st.converged = calibration.converged();
  st.estimate = calibration.estimate();
  return st;
}

EncoderSelfCalibration fitCalibrationToTruth(const std::vector<CalibrationSample>& samples,
                                             const EncoderSelfCalibrationConfig& config,
                                             const EncoderCalibration& assumed) {
  EncoderSelfCalibration fit(config, assumed);
  const IcpObservability everything;  // the truth constrains every figure
  TurnOnsetTracker onsets;            // the same turn-onset model as the online learning
  for (size_t k = 0; k < samples.size(); ++k) {
    const CalibrationSample& s = samples[k];
    if (k > 0 && s.t0 != samples[k - 1].t1) fit.interrupt();  // a stretch without truth in between
    const double share = onsets.share(std::copysign(s.encoder.head<2>().norm(), s.encoder[kIncX]),
                                      s.encoder[kIncYaw], s.t0, s.t1);
    fit.add(s.encoder, s.truth, s.t1 - s.t0, everything, share);
  }
  fit.interrupt();  // the last windows count too
  return fit;
}

OfflineEvaluation evaluateOffline(const RecordedRun& run, const OfflineOdometryResult& result) {
  OfflineEvaluation e;
  e.encoder = evaluateTrajectory(run.truth, result.encoder).errors;
  e.icp_only = evaluateTrajectory(run.truth, result.icp_only).errors;
  e.fused = evaluateTrajectory(run.truth, result.fused).errors;
  return e;
}

}  // namespace wheelchair_nav
