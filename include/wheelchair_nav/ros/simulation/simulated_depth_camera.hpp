#pragma once
// One simulated Kinect on ROS: renders its depth image from the chair's true pose (the
// platform's mount) and publishes it with its camera_info, as a driver would, with the faults
// of the FaultInjector applied. Its extrinsics are the chair profile's (what the software is told).
#include <geometry_msgs/TransformStamped.h>
#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <deque>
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

  /// Renders the frame of the chair at `base_pose` (when anybody listens), stamped `stamp`,
  /// faults applied, and publishes it at once, or, when `send_at` is after `now` (a driver's
  /// latency, SensorClock), holds it until release() reaches send_at.
  void publish(const ros::Time& stamp, const Pose2D& base_pose, const FaultInjector& faults, double since_start,
               bool depth_lost, double now = 0.0, double send_at = 0.0);
  /// Publishes the frames held until `now` or earlier, in order.
  void release(double now);
  /// The `stamp` of the last frame published (-1 before any).
  double lastSentStamp() const { return last_sent_stamp_; }

 private:
  CameraMount mount_, told_;
  std::string base_frame_;
  std::unique_ptr<SimulatedKinect> kinect_;
  ros::Publisher image_pub_, info_pub_;
  std::vector<uint8_t> last_data_;  // for the frozen-frame fault
  struct Held {
    double send_at, stamp;
    sensor_msgs::ImagePtr image;
    sensor_msgs::CameraInfoPtr info;
  };
  std::deque<Held> held_;  // rendered, not yet arrived (in send_at order)
  double last_sent_stamp_ = -1.0;
  void send(const Held& frame);
};

}  // namespace wheelchair_nav
