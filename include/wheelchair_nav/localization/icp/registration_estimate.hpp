#pragma once
// What one registration of a source against a target produced, before the odometry turns
// it into a RegistrationResult.
#include <Eigen/Geometry>
#include <cstddef>
#include <string>

#include "wheelchair_nav/localization/icp/registration_hessian.hpp"

namespace wheelchair_nav {

struct RegistrationEstimate {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();  ///< maps source points into the target
  bool converged = false;
  int iterations = 0;
  std::string failure;  ///< empty when converged
  /// Normal equations at the solution over the inliers (right-perturbation Jacobians).
  RegistrationHessian normal_equations{Eigen::Isometry3d::Identity()};
  size_t source_points = 0;  ///< source points the registration could use
  size_t inliers = 0;        ///< of those, with a correspondence at the solution
  double fitness = 0.0;      ///< mean squared inlier residual [m^2] (point-to-plane or point-to-point)
  double registration_ms = 0.0;  ///< the registration proper (PCL's align)
  double covariance_ms = 0.0;    ///< extra work for normal_equations outside align, if any
};

}  // namespace wheelchair_nav
