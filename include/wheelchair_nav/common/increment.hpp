#pragma once
// The local 6-DoF increment of the paper (state S_i of eq. 5): the motion of the base frame
// between two instants, expressed in the earlier base frame, as (x, y, z, roll, pitch, yaw).
// Angles follow tf's fixed-axis roll-pitch-yaw convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
#include <Eigen/Geometry>
#include <cmath>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Position of each component in an increment and in its 6x6 covariance.
enum IncrementIndex : int { kIncX = 0, kIncY = 1, kIncZ = 2, kIncRoll = 3, kIncPitch = 4, kIncYaw = 5 };

inline Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// (roll, pitch, yaw) with pitch in [-pi/2, pi/2]. At gimbal lock (pitch = +-pi/2) only
/// roll -+ yaw is defined; yaw is then reported as 0.
inline Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch > 1e-12) return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
  return Eigen::Vector3d(std::atan2(-R(2, 0) * R(0, 1), R(1, 1)), pitch, 0.0);
}

inline Eigen::Isometry3d isometryFromIncrement(const Vector6d& inc) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotationFromRpy(inc[kIncRoll], inc[kIncPitch], inc[kIncYaw]);
  T.translation() = inc.head<3>();
  return T;
}

inline Vector6d incrementFromIsometry(const Eigen::Isometry3d& T) {
  Vector6d inc;
  inc.head<3>() = T.translation();
  inc.tail<3>() = rpyFromRotation(T.linear());
  return inc;
}

/// A planar motion as an increment: z, roll and pitch are zero (what eq. 7 predicts).
inline Vector6d incrementFromPose2D(const Pose2D& p) {
  Vector6d inc = Vector6d::Zero();
  inc[kIncX] = p.x;
  inc[kIncY] = p.y;
  inc[kIncYaw] = p.yaw;
  return inc;
}

/// The planar part of an increment (x, y, yaw); z, roll and pitch are dropped.
inline Pose2D pose2DFromIncrement(const Vector6d& inc) {
  return Pose2D{inc[kIncX], inc[kIncY], normalizeAngle(inc[kIncYaw])};
}

inline Eigen::Isometry3d isometryFromPose2D(const Pose2D& p) { return isometryFromIncrement(incrementFromPose2D(p)); }

/// Projection of a 3-D pose onto the floor: its x, y and the heading of its x axis.
inline Pose2D planarProjection(const Eigen::Isometry3d& T) {
  return Pose2D{T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

/// a - b component-wise, with the three angle differences wrapped into (-pi, pi], so that an
/// error or innovation across the +-pi seam stays small.
inline Vector6d incrementDifference(const Vector6d& a, const Vector6d& b) {
  Vector6d d = a - b;
  for (int i = kIncRoll; i <= kIncYaw; ++i) d[i] = normalizeAngle(d[i]);
  return d;
}

/// Adjoint of T for twists ordered (translation, rotation): maps a small right-perturbation of
/// X into the frame in which T X T^-1 lives (eq. 4's change of frame of covariances).
inline Matrix6d adjoint(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  const Eigen::Vector3d t = T.translation();
  Eigen::Matrix3d t_hat;
  t_hat << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.topRightCorner<3, 3>() = t_hat * R;
  Ad.bottomRightCorner<3, 3>() = R;
  return Ad;
}

}  // namespace wheelchair_nav
