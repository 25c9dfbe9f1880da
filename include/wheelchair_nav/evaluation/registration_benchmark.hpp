#pragma once
// bench_icp's measurement: one registration method over a recorded sequence of depth frames,
// its time per frame and the drift of its chained increments against the ground truth.
#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/icp/icp_config.hpp"
#include "wheelchair_nav/sensors/depth_image.hpp"
#include "wheelchair_nav/sensors/camera_intrinsics.hpp"

namespace wheelchair_nav {

/// The same frames for every method: clouds, ground truth and the prior of each increment.
struct RegistrationFrames {
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  std::vector<DepthImage> depth;
  std::vector<double> stamps;
  std::vector<Eigen::Isometry3d> T_world_camera;
  std::vector<Eigen::Isometry3d> priors;  ///< priors[i]: T_{i-1, i}; priors[0] unused
  std::string source;
};

struct RegistrationStats {
  std::string name;
  std::string description;
  double ms_p50 = 0.0, ms_p95 = 0.0, ms_max = 0.0;
  double drift_pct = 0.0, end_drift_mm = 0.0, end_drift_deg = 0.0;
  double path_m = 0.0;
  int failures = 0;
  double mean_iterations = 0.0;
  double mean_inlier_ratio = 0.0;
  double mean_source_points = 0.0;
  std::string first_failure;
};

/// The frames of a TUM RGB-D sequence that have ground truth (at most `max_frames`), with
/// identity priors. Throws std::runtime_error when fewer than two.
RegistrationFrames readTumRegistrationFrames(const std::string& directory, const CameraIntrinsics& intrinsics,
                                             std::optional<int> max_frames);

/// Writes the frames as a TUM RGB-D sequence (readable by readTumRegistrationFrames).
void writeTumRegistrationFrames(const std::string& directory, const RegistrationFrames& frames);

/// Registers every frame with IcpOdometry(config), seeded with its prior. Time per frame is
/// wall-clock including preprocessing, without the extra covariance pass of PCL's methods.
/// name and description stay empty.
RegistrationStats benchmarkRegistration(const IcpConfig& config, const RegistrationFrames& frames);

/// The priors chained alone ("prior"): what the registrations are to improve on.
RegistrationStats chainPriors(const RegistrationFrames& frames);

}  // namespace wheelchair_nav
