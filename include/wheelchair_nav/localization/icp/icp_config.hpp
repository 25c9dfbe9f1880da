#pragma once
// Parameters of the Kinect ICP odometry (paper III-B): preprocessing, registration method,
// target policy. Defaults are the fast organised point-to-plane mode; the presets give the
// paper's point-to-point ICP and PCL's GICP on the same preprocessing.
#include <limits>
#include <string>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"

namespace wheelchair_nav {

enum class IcpMethod {
  kOrganizedPointToPlane,  ///< projective association on the organised grid, robust Gauss-Newton (default)
  kPointToPoint,           ///< pcl::IterativeClosestPoint (the paper's)
  kPointToPlane,           ///< pcl::IterativeClosestPointWithNormals, point-to-plane LLS
  kGeneralized,            ///< pcl::GeneralizedIterativeClosestPoint
};
const char* toString(IcpMethod method);
/// "organized" (or "organized_point_to_plane"), "point_to_point", "point_to_plane", "gicp";
/// returns false for anything else.
bool parseIcpMethod(const std::string& name, IcpMethod& method);

enum class DownsampleMode {
  kNone,             ///< keep every point (the cloud stays organised)
  kOrganizedStride,  ///< every stride-th pixel of every stride-th row: stays organised
  kVoxel,            ///< pcl::VoxelGrid centroids: unorganised
};

enum class IcpTarget {
  kPreviousFrame,  ///< register each frame against the one before (the paper)
  kKeyframe,       ///< against a keyframe, replaced when the motion since it is large
};

/// "stride", "voxel", "none"; false for anything else.
bool parseDownsampleMode(const std::string& name, DownsampleMode& mode);
const char* toString(DownsampleMode mode);
/// "previous", "keyframe"; false for anything else.
bool parseIcpTarget(const std::string& name, IcpTarget& target);
const char* toString(IcpTarget target);

struct PreprocessConfig {
  /// Intrinsics of the input cloud's pixel grid (organised input must be width x height).
  CameraIntrinsics intrinsics;
  /// Points kept have min_range_m <= |p| <= max_range_m (distance from the optical centre).
  double min_range_m = 0.4;
  double max_range_m = 5.0;  ///< Kinect v1: 0.5-5 m (at 4 m a low camera lost its walls)
  DownsampleMode downsample = DownsampleMode::kOrganizedStride;
  int stride = 4;               ///< kOrganizedStride: pixel step; the grid's intrinsics are divided by it
  double voxel_size_m = 0.02;   ///< kVoxel: leaf size
  bool compute_normals = true;  ///< point-to-plane methods need them
  // Organised normals (average 3-D gradient over integral images, see OrganizedNormalEstimator):
  // a window's points must lie within floor + per_m2 * depth^2 (RMS) of its plane.
  int normal_window_radius_px = 6;         ///< half side of the gradient window, input pixels
  double normal_plane_rms_floor_m = 0.003;
  double normal_plane_rms_per_m2 = 0.006;
  /// Organised grid: a normal differing from a 4-neighbour's by more than this is dropped
  /// (creases blur normals over a window; 0 keeps them all).
  double normal_max_neighbour_angle_deg = 20.0;
  // Unorganised normals (pcl::NormalEstimation on a kd-tree).
  int normal_k_neighbours = 15;
  /// Empty when valid, else "name: why" for the first bad parameter.
  std::string validate() const;
};

struct IcpConfig {
  IcpMethod method = IcpMethod::kOrganizedPointToPlane;
  PreprocessConfig preprocess;

  int max_iterations = 15;
  /// Correspondences farther apart than this (point to point) are ignored.
  double max_correspondence_distance_m = 0.2;
  /// Stock PCL methods: PCL's transformation epsilon (squared translation of one step) and
  /// Euclidean fitness epsilon; 0 keeps PCL's own default for GICP.
  double transformation_epsilon = 1e-8;
  double euclidean_fitness_epsilon = -std::numeric_limits<double>::max();
  int gicp_k_correspondences = 20;

  // Organised point-to-plane.
  double convergence_translation_m = 1e-4;   ///< stop when one step moves less than this ...
  double convergence_rotation_rad = 1e-4;    ///< ... and turns less than this
  double max_normal_angle_deg = 30.0;        ///< source and target normals must agree this well
  // Residual noise sigma(z) = floor + per_m2 * z^2: weights 1 / sigma^2, Huber beyond
  // huber_sigmas (see ResidualNoiseModel).
  double residual_sigma_floor_m = 0.002;
  double residual_sigma_per_m2 = 0.0025;
  double huber_sigmas = 3.0;
  int coarse_source_step = 2;                ///< first iterations on every n-th source point
  /// Eigenvalues of the (per-correspondence) Hessian below this times the largest are
  /// degenerate: steps along them are not taken (the prior is kept there) and they are counted.
  double degeneracy_eigenvalue_ratio = 2e-3;

  // Acceptance (all methods).
  int min_correspondences = 50;
  /// Inliers / usable source points at convergence. A registration that slid into a wrong
  /// minimum keeps few inliers (about 0.3 in the simulated lab, against 0.75-0.97 when right).
  double min_inlier_ratio = 0.5;

  // Target policy.
  IcpTarget target = IcpTarget::kKeyframe;
  double keyframe_distance_m = 0.15;  ///< kKeyframe: new keyframe when farther than this ...
  double keyframe_angle_deg = 8.0;    ///< ... or turned more than this since the keyframe

  /// Empty when valid, else "name: why" for the first bad parameter.
  std::string validate() const;

  /// The paper's point-to-point ICP (pcl::IterativeClosestPoint): voxel 2 cm, maximum
  /// correspondence distance 5 cm, 50 iterations, no normals, against the previous frame.
  static IcpConfig paperPointToPoint();
  /// PCL's GICP at voxel 2 cm (k = 20 covariances), maximum correspondence distance 5 cm.
  static IcpConfig pclGeneralized();
  /// PCL's point-to-plane ICP at voxel 2 cm with kd-tree normals.
  static IcpConfig pclPointToPlane();
};

}  // namespace wheelchair_nav
