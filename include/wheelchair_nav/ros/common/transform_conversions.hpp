#pragma once
// Conversions between tf2 messages, Eigen and the core's 6-DoF increments.
#include <geometry_msgs/Transform.h>
#include <tf2_eigen/tf2_eigen.h>

#include <Eigen/Geometry>
#include <boost/array.hpp>

#include "wheelchair_nav/common/increment.hpp"  // adjoint(), used with these conversions

namespace wheelchair_nav {

inline Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  return T;
}

inline geometry_msgs::Transform toTransformMsg(const Eigen::Isometry3d& T) {
  geometry_msgs::Transform t;
  t.translation.x = T.translation().x();
  t.translation.y = T.translation().y();
  t.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.rotation());
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  return t;
}

inline Eigen::Matrix<double, 6, 6> toMatrix6(const boost::array<double, 36>& a) {
  return Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(a.data());
}

inline void toArray36(const Eigen::Matrix<double, 6, 6>& m, boost::array<double, 36>& a) {
  Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(a.data()) = m;
}

}  // namespace wheelchair_nav
