#include "wheelchair_nav/evaluation/registration_benchmark.hpp"

#include <chrono>
#include <stdexcept>

#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/localization/icp/icp_odometry.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_writer.hpp"

namespace wheelchair_nav {

namespace {

constexpr double kPi = 3.14159265358979323846;

double cameraStep(const RegistrationFrames& frames, size_t i) {
  return (frames.T_world_camera[i].translation() - frames.T_world_camera[i - 1].translation()).norm();
}

/// The end drift of `estimate` (the chained increments) against the last true pose.
void setEndDrift(const Eigen::Isometry3d& estimate, const RegistrationFrames& frames, RegistrationStats& stats) {
  const Eigen::Isometry3d& truth = frames.T_world_camera.back();
  stats.end_drift_mm = 1000.0 * (estimate.translation() - truth.translation()).norm();
  stats.end_drift_deg = Eigen::AngleAxisd(truth.linear().transpose() * estimate.linear()).angle() * 180.0 / kPi;
  stats.drift_pct = stats.path_m > 0.0 ? 0.1 * stats.end_drift_mm / stats.path_m : 0.0;
}

}  // namespace

RegistrationFrames readTumRegistrationFrames(const std::string& directory, const CameraIntrinsics& intrinsics,
                                             std::optional<int> max_frames) {
  const TumRgbdSequence sequence(directory);
  RegistrationFrames frames;
  frames.source = "TUM RGB-D sequence " + directory;
  for (size_t i = 0; i < sequence.size(); ++i) {
    if (max_frames && static_cast<int>(frames.clouds.size()) >= *max_frames) break;
    const TumRgbdFrame& frame = sequence.frame(i);
    if (!frame.has_ground_truth) continue;  // drift needs it for every frame used
    frames.depth.push_back(sequence.loadDepth(i));
    frames.clouds.push_back(depthImageToCloud(frames.depth.back(), intrinsics));
    frames.stamps.push_back(frame.stamp);
    frames.T_world_camera.push_back(frame.T_world_camera);
    frames.priors.push_back(Eigen::Isometry3d::Identity());
  }
  if (frames.clouds.size() < 2) throw std::runtime_error("fewer than two frames with ground truth in " + directory);
  return frames;
}

void writeTumRegistrationFrames(const std::string& directory, const RegistrationFrames& frames) {
  TumRgbdWriter writer(directory);
  for (size_t i = 0; i < frames.depth.size(); ++i)
    writer.addFrame(frames.stamps[i], frames.depth[i], frames.T_world_camera[i]);
}

RegistrationStats chainPriors(const RegistrationFrames& frames) {
  RegistrationStats stats;
  stats.name = "prior";
  stats.description = "the priors chained, no registration";
  Eigen::Isometry3d estimate = frames.T_world_camera.front();
  for (size_t i = 1; i < frames.clouds.size(); ++i) {
    estimate = estimate * frames.priors[i];
    stats.path_m += cameraStep(frames, i);
  }
  setEndDrift(estimate, frames, stats);
  return stats;
}

RegistrationStats benchmarkRegistration(const IcpConfig& config, const RegistrationFrames& frames) {
  RegistrationStats stats;
  IcpOdometry odometry(config);
  std::vector<double> ms;
  Eigen::Isometry3d estimate = frames.T_world_camera.front();
  using Clock = std::chrono::steady_clock;
  for (size_t i = 0; i < frames.clouds.size(); ++i) {
    const Clock::time_point start = Clock::now();
    const RegistrationResult result = odometry.registerCloud(frames.clouds[i], frames.priors[i]);
    const double wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (i == 0) continue;
    ms.push_back(wall_ms - result.covariance_ms);  // PCL's methods: our extra covariance pass excluded
    estimate = estimate * result.T_prev_curr;      // the prior where registration failed
    if (!result.converged && stats.failures++ == 0) stats.first_failure = "frame " + std::to_string(i) + ": " + result.failure;
    stats.mean_iterations += result.iterations;
    stats.mean_inlier_ratio += result.inlier_ratio;
    stats.mean_source_points += static_cast<double>(result.source_points);
    stats.path_m += cameraStep(frames, i);
  }
  const double increments = static_cast<double>(ms.size());
  stats.mean_iterations /= increments;
  stats.mean_inlier_ratio /= increments;
  stats.mean_source_points /= increments;
  stats.ms_p50 = percentile(ms, 0.5);
  stats.ms_p95 = percentile(ms, 0.95);
  stats.ms_max = percentile(ms, 1.0);
  setEndDrift(estimate, frames, stats);
  return stats;
}

}  // namespace wheelchair_nav
