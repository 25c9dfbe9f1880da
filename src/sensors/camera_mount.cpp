#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {

Eigen::Isometry3d linkToOptical() {
  Eigen::Matrix3d R;  // columns: the optical axes expressed in the body frame
  R << 0, 0, 1,
      -1, 0, 0,
       0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  return T;
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = xyz;
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace wheelchair_nav
