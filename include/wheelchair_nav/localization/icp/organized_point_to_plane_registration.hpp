#pragma once
// Point-to-plane ICP between organised clouds inside PCL's Registration framework:
// projective association (OrganizedProjectionCorrespondenceEstimation) and robust
// Gauss-Newton steps (PointToPlaneGaussNewton), coarse to fine over the source points.
#include <memory>
#include <string>

#include <pcl/point_types.h>
#include <pcl/registration/registration.h>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"
#include "wheelchair_nav/localization/icp/registration_hessian.hpp"
#include "wheelchair_nav/localization/icp/residual_noise_model.hpp"

namespace wheelchair_nav {

class OrganizedProjectionCorrespondenceEstimation;
class PointToPlaneGaussNewton;

/// Source: any cloud with normals (points without a normal are skipped). Target: an
/// organised cloud with normals on the grid given by setTargetIntrinsics. The final
/// transformation maps source points into the target frame (as every PCL registration).
/// Iterates on every coarse_step-th source point until a step is smaller than the
/// convergence thresholds, then on all of them until it is again (or the iteration limit,
/// which, as in PCL, still counts as converged). No kd-tree is ever built.
class OrganizedPointToPlaneRegistration : public pcl::Registration<pcl::PointNormal, pcl::PointNormal, float> {
 public:
  OrganizedPointToPlaneRegistration();
  ~OrganizedPointToPlaneRegistration() override;

  void setTargetIntrinsics(const CameraIntrinsics& intrinsics);
  void setMaxNormalAngle(double radians);
  void setNoiseModel(const ResidualNoiseModel& model);
  void setDegeneracyRatio(double ratio);
  void setConvergenceThresholds(double translation_m, double rotation_rad);
  void setCoarseSourceStep(int step) { coarse_step_ = step < 1 ? 1 : step; }
  void setMinimumCorrespondences(unsigned count) { min_number_correspondences_ = count; }

  // After align():
  /// Normal equations of the last step (all usable source points, noise-model weights; it
  /// was below the convergence thresholds, so they are those at the solution), with the
  /// Jacobian taken with respect to a right-perturbation of the result.
  const RegistrationHessian& finalNormalEquations() const { return *final_normal_equations_; }
  size_t usableSourcePoints() const { return usable_->size(); }
  int iterations() const { return nr_iterations_; }
  bool reachedIterationLimit() const { return reached_iteration_limit_; }
  int frozenDirections() const { return frozen_directions_; }
  /// Why the last align() did not converge; empty when it did.
  const std::string& failure() const { return failure_; }

 protected:
  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

 private:
  /// moved_[i] = T * input_[i] (point and normal) for i in indices.
  void moveSource(const pcl::Indices& indices, const Eigen::Matrix4d& T);

  std::shared_ptr<OrganizedProjectionCorrespondenceEstimation> projection_;
  std::shared_ptr<PointToPlaneGaussNewton> gauss_newton_;
  ResidualNoiseModel noise_;
  double convergence_translation_ = 2e-5;
  double convergence_rotation_ = 2e-5;
  int coarse_step_ = 2;
  pcl::IndicesPtr usable_;
  pcl::IndicesPtr coarse_;
  PointCloudSourcePtr moved_;
  std::unique_ptr<RegistrationHessian> final_normal_equations_;
  bool reached_iteration_limit_ = false;
  int frozen_directions_ = 0;
  std::string failure_;
};

}  // namespace wheelchair_nav
