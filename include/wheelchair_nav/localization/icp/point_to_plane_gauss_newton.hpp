#pragma once
// One robust Gauss-Newton step of point-to-plane ICP, as a PCL transformation estimator.
#include <Eigen/Core>
#include <cstddef>

#include <pcl/point_types.h>
#include <pcl/registration/transformation_estimation.h>

#include "wheelchair_nav/localization/icp/residual_noise_model.hpp"

namespace wheelchair_nav {

/// Minimises sum_i w_i (n_i . (T p_i - q_i))^2 over a small T = (exp(omega), v) linearised at
/// the identity (the source is expected already moved by the current estimate, as
/// pcl::IterativeClosestPoint does), n_i the TARGET normal, w_i the noise model's weight of
/// the residual at the target point's depth. The rotation's lever arm is the midpoint of p_i
/// and q_i (see the .cpp: it keeps depth noise from biasing the rotation). Directions of the
/// 6x6 normal equations (rotation scaled by the weighted RMS lever arm L, so that it compares
/// with translation) whose eigenvalue is below degeneracy_ratio times the largest are not
/// stepped along (a blank wall leaves sliding along it to the prior instead of to noise).
class PointToPlaneGaussNewton
    : public pcl::registration::TransformationEstimation<pcl::PointNormal, pcl::PointNormal, float> {
 public:
  using Base = pcl::registration::TransformationEstimation<pcl::PointNormal, pcl::PointNormal, float>;
  using Matrix4 = Base::Matrix4;

  void setNoiseModel(const ResidualNoiseModel& model) { noise_ = model; }
  void setDegeneracyRatio(double ratio) { degeneracy_ratio_ = ratio; }

  void estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                   const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                   Matrix4& transformation_matrix) const override;
  void estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src, const pcl::Indices& indices_src,
                                   const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                   Matrix4& transformation_matrix) const override;
  void estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src, const pcl::Indices& indices_src,
                                   const pcl::PointCloud<pcl::PointNormal>& cloud_tgt, const pcl::Indices& indices_tgt,
                                   Matrix4& transformation_matrix) const override;
  void estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                   const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                   const pcl::Correspondences& correspondences,
                                   Matrix4& transformation_matrix) const override;

  // Of the last step, at its linearisation point: directions not stepped along,
  // correspondences used, J^T W J (left perturbation, full), sum w r^2 and sum r^2.
  int lastFrozenDirections() const { return last_frozen_directions_; }
  size_t lastCorrespondences() const { return last_correspondences_; }
  const Eigen::Matrix<double, 6, 6>& lastHessian() const { return last_hessian_; }
  double lastWeightedSquaredResiduals() const { return last_weighted_sse_; }
  double lastSquaredResiduals() const { return last_sse_; }
  double lastLeverArm() const { return last_lever_arm_; }

 private:
  template <typename PairAt>
  void solve(size_t count, const pcl::PointCloud<pcl::PointNormal>& src, const pcl::PointCloud<pcl::PointNormal>& tgt,
             PairAt pair_at, Matrix4& transformation_matrix) const;

  ResidualNoiseModel noise_;
  double degeneracy_ratio_ = 2e-3;
  // Diagnostics of the last (const) call.
  mutable int last_frozen_directions_ = 0;
  mutable size_t last_correspondences_ = 0;
  mutable Eigen::Matrix<double, 6, 6> last_hessian_ = Eigen::Matrix<double, 6, 6>::Zero();
  mutable double last_weighted_sse_ = 0.0;
  mutable double last_sse_ = 0.0;
  mutable double last_lever_arm_ = 1.0;
};

}  // namespace wheelchair_nav
