#include "wheelchair_nav/simulation/simulated_kinect.hpp"

namespace wheelchair_nav {

Eigen::Isometry3d planarToIsometry(const Pose2D& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

SimulatedKinect::SimulatedKinect(const TriangleMesh& world, CameraIntrinsics intrinsics,
                                 KinectNoiseParams noise, const Eigen::Isometry3d& T_base_link,
                                 uint64_t seed)
    : renderer_(world, intrinsics), noise_(noise, seed), T_base_optical_(T_base_link * linkToOptical()) {}

const std::vector<uint16_t>& SimulatedKinect::capture(const Pose2D& base_in_world) {
  renderer_.render(planarToIsometry(base_in_world) * T_base_optical_, frame_);
  noise_.apply(frame_, depth_mm_);
  return depth_mm_;
}

}  // namespace wheelchair_nav
