#include "wheelchair_nav/localization/icp/base_frame_icp_odometry.hpp"

namespace wheelchair_nav {

BaseIncrement BaseFrameIcpOdometry::process(double stamp, const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                            const Eigen::Isometry3d& T_base_camera,
                                            const std::optional<Eigen::Isometry3d>& T_odom_base) {
  BaseIncrement out;
  out.stamp = stamp;
  if (has_previous_ && stamp <= previous_stamp_) {
    reset();
    out.restarted = true;
  }
  // Eq. 2: the encoder motion between the two stamps, in the camera frame.
  out.prior = last_increment_;
  if (T_odom_base && previous_odom_base_) {
    out.prior = previous_odom_base_->inverse() * *T_odom_base;
    out.prior_from_odometry = true;
  }
  const Eigen::Isometry3d prior_camera = T_base_camera.inverse() * out.prior * T_base_camera;
  out.registration = icp_.registerCloud(cloud, prior_camera);
  const RegistrationResult& r = out.registration;

  if (!r.first_frame) {
    // Eqs. 3-4: back into the base frame; covariances by the adjoint.
    out.has_increment = true;
    out.previous_stamp = previous_stamp_;
    out.increment = r.converged ? T_base_camera * r.T_prev_curr * T_base_camera.inverse() : out.prior;
    const Matrix6d Ad = adjoint(T_base_camera);
    const Matrix6d Ad_inv = adjoint(T_base_camera.inverse());
    out.covariance = Ad * r.covariance * Ad.transpose();
    out.information = Ad_inv.transpose() * r.information * Ad_inv;
    last_increment_ = out.increment;
  }
  if (r.first_frame && !r.failure.empty()) return out;  // nothing became the target
  has_previous_ = true;
  previous_stamp_ = stamp;
  previous_odom_base_ = T_odom_base;
  return out;
}

void BaseFrameIcpOdometry::reset() {
  icp_.reset();
  has_previous_ = false;
  previous_stamp_ = 0.0;
  previous_odom_base_.reset();
  last_increment_ = Eigen::Isometry3d::Identity();
}

}  // namespace wheelchair_nav
