#pragma once
// Where a depth camera sits on the chair: its pose in base_link (the chair profile's mounts,
// the simulator's cameras) and the fixed turn from its body frame to its optical frame.
#include <Eigen/Geometry>
#include <string>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"
#include "wheelchair_nav/sensors/kinect_noise_model.hpp"

namespace wheelchair_nav {

/// A Kinect on the chair: its name (topic and frame prefix, e.g. "odom_camera"), its body
/// frame `<name>_link` in base_link (x forward, z up), intrinsics and noise.
struct CameraMount {
  std::string name;
  Eigen::Isometry3d T_base_link = Eigen::Isometry3d::Identity();
  CameraIntrinsics intrinsics;
  KinectNoiseParams noise;
};

/// Rotation from a camera's body frame (x forward, y left, z up) to its optical frame
/// (z forward, x right, y down), as in every ROS camera driver.
Eigen::Isometry3d linkToOptical();

/// Camera body pose from translation and roll-pitch-yaw (fixed axes, as URDF).
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace wheelchair_nav
