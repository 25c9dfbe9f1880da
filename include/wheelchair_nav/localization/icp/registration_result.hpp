#pragma once
// One ICP odometry increment with its uncertainty and diagnostics.
#include <Eigen/Geometry>
#include <cstddef>
#include <string>

#include "wheelchair_nav/localization/icp/registration_hessian.hpp"

namespace wheelchair_nav {

/// Covariance and information are over delta = (x, y, z, roll, pitch, yaw) [m, rad] of a
/// small right-perturbation of T_target_curr: the true pose is T_target_curr * exp(delta),
/// i.e. translation and rotation vector in the CURRENT camera's optical frame. They come
/// from the Gauss-Newton normal equations at convergence: covariance = s^2 (J^T W J)^-1 with
/// s^2 = sum w r^2 / (residuals - 6), information = (J^T W J) / s^2. Organised method: r the
/// point-to-plane residuals, W = the ResidualNoiseModel weights (1 / sigma(z)^2, Huber
/// beyond 3 sigma); stock PCL methods: the nearest-neighbour residuals at the solution
/// (point-to-plane for kPointToPlane, point-to-point otherwise), W = 1. When the target is
/// the previous frame they are also those of T_prev_curr; with a keyframe target they are
/// of T_target_curr only.
struct RegistrationResult {
  bool converged = false;
  bool first_frame = false;  ///< this frame became the first target; no motion estimated
  std::string failure;       ///< why converged is false (empty on success and on the first frame)

  /// ^{k_{i-1}}T_{k_i}: pose of the current camera in the previous camera's frame (maps
  /// current-frame points into the previous frame). The prior when not converged.
  Eigen::Isometry3d T_prev_curr = Eigen::Isometry3d::Identity();
  /// Pose of the current camera in the target's frame (the keyframe, or the previous frame).
  Eigen::Isometry3d T_target_curr = Eigen::Isometry3d::Identity();
  bool keyframe_target = false;  ///< the target was a keyframe older than the previous frame
  bool new_keyframe = false;     ///< this frame is the next registrations' target

  /// When not converged: covariance = 1e6 * I, information = 0, 6 degenerate directions.
  Matrix6d covariance = 1e6 * Matrix6d::Identity();
  Matrix6d information = Matrix6d::Zero();
  /// Eigenvalues of J^T W J / inliers, ascending (parameters in m and rad, so they mix
  /// units; compare them with each other): near zero along directions the scene does not
  /// constrain (a blank wall: sliding along it, turning about its normal).
  Vector6d hessian_eigenvalues = Vector6d::Zero();
  int degenerate_directions = 6;  ///< eigenvalues below degeneracy_eigenvalue_ratio * the largest

  double fitness = 0.0;       ///< mean squared inlier residual [m^2] (point-to-plane for plane methods)
  double inlier_ratio = 0.0;  ///< inliers / usable source points at the solution
  int iterations = 0;
  double preprocess_ms = 0.0;
  double registration_ms = 0.0;  ///< includes the covariance for the organised method
  double covariance_ms = 0.0;    ///< stock methods: rebuilding the normal equations after PCL's align
  size_t input_points = 0;   ///< points in the input cloud (NaN included)
  size_t source_points = 0;  ///< after preprocessing, usable by the registration
  size_t target_points = 0;  ///< valid points of the target
  size_t inliers = 0;
};

}  // namespace wheelchair_nav
