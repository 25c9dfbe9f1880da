#pragma once
// One simulated Kinect v1 on the wheelchair: renders the world from its mount and applies
// the sensor's noise, giving the 16UC1 millimetre image a real driver publishes.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"
#include "wheelchair_nav/sensors/kinect_noise_model.hpp"
#include "wheelchair_nav/simulation/depth_renderer.hpp"

namespace wheelchair_nav {

/// Pose of the base frame in the world for a planar pose (z = 0 on the floor).
Eigen::Isometry3d planarToIsometry(const Pose2D& pose);

class SimulatedKinect {
 public:
  /// T_base_link: camera body frame in the base frame (the extrinsic published on tf).
  SimulatedKinect(const TriangleMesh& world, CameraIntrinsics intrinsics, KinectNoiseParams noise,
                  const Eigen::Isometry3d& T_base_link, uint64_t seed);

  /// Captures one frame with the base at `base_in_world`; the buffer is reused.
  const std::vector<uint16_t>& capture(const Pose2D& base_in_world);

  const CameraIntrinsics& intrinsics() const { return renderer_.intrinsics(); }
  const Eigen::Isometry3d& baseToOptical() const { return T_base_optical_; }

 private:
  DepthRenderer renderer_;
  KinectNoiseModel noise_;
  Eigen::Isometry3d T_base_optical_;
  DepthFrame frame_;
  std::vector<uint16_t> depth_mm_;
};

}  // namespace wheelchair_nav
