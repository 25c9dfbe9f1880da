#include "wheelchair_nav/localization/icp/icp_config.hpp"

#include <cmath>
#include <sstream>

namespace wheelchair_nav {

namespace {

bool positiveFinite(double value) { return value > 0.0 && std::isfinite(value); }

}  // namespace

const char* toString(IcpMethod method) {
  switch (method) {
    case IcpMethod::kOrganizedPointToPlane: return "organized_point_to_plane";
    case IcpMethod::kPointToPoint: return "point_to_point";
    case IcpMethod::kPointToPlane: return "point_to_plane";
    case IcpMethod::kGeneralized: return "gicp";
  }
  return "unknown";
}

bool parseIcpMethod(const std::string& name, IcpMethod& method) {
  if (name == "organized" || name == "organized_point_to_plane") method = IcpMethod::kOrganizedPointToPlane;
  else if (name == "point_to_point") method = IcpMethod::kPointToPoint;
  else if (name == "point_to_plane") method = IcpMethod::kPointToPlane;
  else if (name == "gicp") method = IcpMethod::kGeneralized;
  else return false;
  return true;
}

bool parseDownsampleMode(const std::string& name, DownsampleMode& mode) {
  if (name == "stride") mode = DownsampleMode::kOrganizedStride;
  else if (name == "voxel") mode = DownsampleMode::kVoxel;
  else if (name == "none") mode = DownsampleMode::kNone;
  else return false;
  return true;
}

const char* toString(DownsampleMode mode) {
  switch (mode) {
    case DownsampleMode::kOrganizedStride: return "stride";
    case DownsampleMode::kVoxel: return "voxel";
    case DownsampleMode::kNone: return "none";
  }
  return "unknown";
}

bool parseIcpTarget(const std::string& name, IcpTarget& target) {
  if (name == "previous") target = IcpTarget::kPreviousFrame;
  else if (name == "keyframe") target = IcpTarget::kKeyframe;
  else return false;
  return true;
}

const char* toString(IcpTarget target) {
  return target == IcpTarget::kKeyframe ? "keyframe" : "previous";
}

std::string PreprocessConfig::validate() const {
  std::ostringstream why;
  const CameraIntrinsics& k = intrinsics;
  if (k.width < 1 || k.height < 1) why << "intrinsics: image size must be positive, got " << k.width << "x" << k.height;
  else if (!positiveFinite(k.fx) || !positiveFinite(k.fy)) why << "intrinsics: focal lengths must be > 0, got " << k.fx << ", " << k.fy;
  else if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) why << "intrinsics: principal point must be finite";
  else if (!(min_range_m >= 0.0 && std::isfinite(min_range_m))) why << "min_range_m: must be >= 0, got " << min_range_m;
  else if (!(max_range_m > min_range_m)) why << "max_range_m: must exceed min_range_m, got " << max_range_m;
  else if (downsample == DownsampleMode::kOrganizedStride && (stride < 1 || stride > 64))
    why << "stride: must be in [1, 64], got " << stride;
  else if (downsample == DownsampleMode::kVoxel && !(voxel_size_m >= 1e-4 && voxel_size_m <= 1.0))
    why << "voxel_size_m: must be in [1e-4, 1] m, got " << voxel_size_m;
  else if (normal_window_radius_px < 1 || normal_window_radius_px > 64)
    why << "normal_window_radius_px: must be in [1, 64], got " << normal_window_radius_px;
  else if (!(normal_plane_rms_floor_m >= 0.0 && std::isfinite(normal_plane_rms_floor_m)))
    why << "normal_plane_rms_floor_m: must be >= 0, got " << normal_plane_rms_floor_m;
  else if (!(normal_plane_rms_per_m2 >= 0.0 && std::isfinite(normal_plane_rms_per_m2)))
    why << "normal_plane_rms_per_m2: must be >= 0, got " << normal_plane_rms_per_m2;
  else if (!(normal_max_neighbour_angle_deg >= 0.0 && normal_max_neighbour_angle_deg <= 180.0))
    why << "normal_max_neighbour_angle_deg: must be in [0, 180], got " << normal_max_neighbour_angle_deg;
  else if (normal_k_neighbours < 3) why << "normal_k_neighbours: must be >= 3, got " << normal_k_neighbours;
  return why.str();
}

std::string IcpConfig::validate() const {
  const std::string preprocess_error = preprocess.validate();
  if (!preprocess_error.empty()) return "preprocess." + preprocess_error;
  std::ostringstream why;
  const bool organized = method == IcpMethod::kOrganizedPointToPlane;
  if (organized && preprocess.downsample == DownsampleMode::kVoxel)
    why << "preprocess.downsample: the organized method needs an organised cloud (stride or none, not voxel)";
  else if ((organized || method == IcpMethod::kPointToPlane) && !preprocess.compute_normals)
    why << "preprocess.compute_normals: point-to-plane methods need normals";
  else if (max_iterations < 1 || max_iterations > 1000) why << "max_iterations: must be in [1, 1000], got " << max_iterations;
  else if (!positiveFinite(max_correspondence_distance_m))
    why << "max_correspondence_distance_m: must be > 0, got " << max_correspondence_distance_m;
  else if (!(transformation_epsilon >= 0.0)) why << "transformation_epsilon: must be >= 0, got " << transformation_epsilon;
  else if (std::isnan(euclidean_fitness_epsilon)) why << "euclidean_fitness_epsilon: must not be NaN";
  else if (gicp_k_correspondences < 3) why << "gicp_k_correspondences: must be >= 3, got " << gicp_k_correspondences;
  else if (!positiveFinite(convergence_translation_m))
    why << "convergence_translation_m: must be > 0, got " << convergence_translation_m;
  else if (!positiveFinite(convergence_rotation_rad))
    why << "convergence_rotation_rad: must be > 0, got " << convergence_rotation_rad;
  else if (!(max_normal_angle_deg > 0.0 && max_normal_angle_deg <= 180.0))
    why << "max_normal_angle_deg: must be in (0, 180], got " << max_normal_angle_deg;
  else if (!positiveFinite(residual_sigma_floor_m))
    why << "residual_sigma_floor_m: must be > 0, got " << residual_sigma_floor_m;
  else if (!(residual_sigma_per_m2 >= 0.0 && std::isfinite(residual_sigma_per_m2)))
    why << "residual_sigma_per_m2: must be >= 0, got " << residual_sigma_per_m2;
  else if (!positiveFinite(huber_sigmas)) why << "huber_sigmas: must be > 0, got " << huber_sigmas;
  else if (coarse_source_step < 1 || coarse_source_step > 16)
    why << "coarse_source_step: must be in [1, 16], got " << coarse_source_step;
  else if (!(degeneracy_eigenvalue_ratio >= 0.0 && degeneracy_eigenvalue_ratio < 1.0))
    why << "degeneracy_eigenvalue_ratio: must be in [0, 1), got " << degeneracy_eigenvalue_ratio;
  else if (min_correspondences < 6) why << "min_correspondences: must be >= 6 (six unknowns), got " << min_correspondences;
  else if (!(min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0))
    why << "min_inlier_ratio: must be in [0, 1], got " << min_inlier_ratio;
  else if (!positiveFinite(keyframe_distance_m)) why << "keyframe_distance_m: must be > 0, got " << keyframe_distance_m;
  else if (!positiveFinite(keyframe_angle_deg)) why << "keyframe_angle_deg: must be > 0, got " << keyframe_angle_deg;
  return why.str();
}

IcpConfig IcpConfig::paperPointToPoint() {
  IcpConfig config;
  config.method = IcpMethod::kPointToPoint;
  config.preprocess.downsample = DownsampleMode::kVoxel;
  config.preprocess.voxel_size_m = 0.02;
  config.preprocess.compute_normals = false;
  config.max_iterations = 50;
  config.max_correspondence_distance_m = 0.05;
  config.transformation_epsilon = 1e-8;
  config.target = IcpTarget::kPreviousFrame;
  return config;
}

IcpConfig IcpConfig::pclGeneralized() {
  IcpConfig config = paperPointToPoint();
  config.method = IcpMethod::kGeneralized;
  config.transformation_epsilon = 0.0;  // GICP's own (5e-4 m)
  return config;
}

IcpConfig IcpConfig::pclPointToPlane() {
  IcpConfig config = paperPointToPoint();
  config.method = IcpMethod::kPointToPlane;
  config.preprocess.compute_normals = true;
  return config;
}

}  // namespace wheelchair_nav
