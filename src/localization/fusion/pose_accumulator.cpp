#include "wheelchair_nav/localization/fusion/pose_accumulator.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {
namespace {

/// d(body perturbation of exp(increment)) / d(increment parameters): a translation change is
/// seen in the new base's axes (R^T), and roll-pitch-yaw rates map to the body angular rate by
/// E, for R = Rz(yaw) Ry(pitch) Rx(roll).
Matrix6d incrementParameterJacobian(const Vector6d& increment, const Eigen::Matrix3d& R) {
  const double sr = std::sin(increment[kIncRoll]), cr = std::cos(increment[kIncRoll]);
  const double sp = std::sin(increment[kIncPitch]), cp = std::cos(increment[kIncPitch]);
  Eigen::Matrix3d E;
  E << 1, 0, -sp,  //
      0, cr, sr * cp,  //
      0, -sr, cr * cp;
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = R.transpose();
  J.bottomRightCorner<3, 3>() = E;
  return J;
}

}  // namespace

PoseAccumulator::PoseAccumulator(const Eigen::Isometry3d& start, const Matrix6d& start_covariance) {
  reset(start, start_covariance);
}

void PoseAccumulator::reset(const Eigen::Isometry3d& start, const Matrix6d& start_covariance) {
  if (!start.matrix().allFinite() || !start_covariance.allFinite())
    throw std::invalid_argument("PoseAccumulator::reset: non-finite start pose or covariance");
  pose_ = start;
  covariance_ = start_covariance;
  increments_ = 0;
}

void PoseAccumulator::add(const Vector6d& increment, const Matrix6d& increment_covariance) {
  if (!increment.allFinite() || !increment_covariance.allFinite())
    throw std::invalid_argument("PoseAccumulator::add: non-finite increment or covariance");
  const Eigen::Isometry3d delta = isometryFromIncrement(increment);
  // T exp(xi) D exp(d) = T D exp(Ad(D^-1) xi) exp(d), to first order T D exp(Ad(D^-1) xi + d).
  const Matrix6d A = adjoint(delta.inverse());
  const Matrix6d J = incrementParameterJacobian(increment, delta.linear());
  covariance_ = A * covariance_ * A.transpose() + J * increment_covariance * J.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());

  pose_ = pose_ * delta;
  // Thousands of products drift off SO(3); re-normalising keeps the rotation a rotation.
  pose_.linear() = Eigen::Quaterniond(pose_.linear()).normalized().toRotationMatrix();
  ++increments_;
}

Matrix6d PoseAccumulator::mapCovariance() const {
  // Body (rho, phi) -> map axes: dp = R rho, and R exp(phi) = exp(R phi) R.
  Matrix6d G = Matrix6d::Zero();
  G.topLeftCorner<3, 3>() = pose_.linear();
  G.bottomRightCorner<3, 3>() = pose_.linear();
  return G * covariance_ * G.transpose();
}

Eigen::Matrix3d PoseAccumulator::planarCovariance() const {
  const Matrix6d map = mapCovariance();
  const int idx[3] = {kIncX, kIncY, kIncYaw};
  Eigen::Matrix3d planar;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) planar(r, c) = map(idx[r], idx[c]);
  return planar;
}

Eigen::Isometry3d PoseAccumulator::mapToOdom(const Eigen::Isometry3d& T_odom_base) const {
  return pose_ * T_odom_base.inverse();
}

Pose2D PoseAccumulator::mapToOdom(const Pose2D& odom_base) const { return planarPose() * odom_base.inverse(); }

}  // namespace wheelchair_nav
