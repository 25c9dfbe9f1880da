#pragma once
// One simulated Kinect on ROS: renders its depth image from the chair's true pose (the
// platform's mount) and publishes it with its camera_info, as a driver would, with the faults
// of the FaultInjector applied. Its extrinsics are the chair profile's (what the software is told).
#include <geometry_msgs/TransformStamped.h>
#include <ros/node_handle.h>
#include <ros/publisher.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wheelchair_nav/simulation/fault_injector.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"

namespace wheelchair_nav {

class SimulatedDepthCamera {
 public:
  /// `mount`: the true one (rendered); `told`: the chair profile's (published).
  SimulatedDepthCamera(ros::NodeHandle& nh, const TriangleMesh& world, const CameraMount& mount,
                       const CameraMount& told, const std::string& base_frame, uint64_t seed);

  const std::string& name() const { return mount_.name; }
  /// base -> <name>_link (the told mount) -> <name>_depth_optical_frame, stamped `stamp`.
  std::vector<geometry_msgs::TransformStamped> extrinsics(const ros::Time& stamp) const;
  /// "x: the chair profile's mount ... is 0.010 m / 0.500 deg off ..." when told != true, else "".
  std::string mountDifference() const;

  /// Renders and publishes the frame at `stamp` (when anybody listens), faults applied.
  void publish(const ros::Time& stamp, const Pose2D& base_pose, const FaultInjector& faults, double since_start,
               bool depth_lost);

 private:
  CameraMount mount_, told_;
  std::string base_frame_;
  std::unique_ptr<SimulatedKinect> kinect_;
  ros::Publisher image_pub_, info_pub_;
  std::vector<uint8_t> last_data_;  // for the frozen-frame fault
};

}  // namespace wheelchair_nav
