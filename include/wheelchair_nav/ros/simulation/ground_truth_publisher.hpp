#pragma once
// The simulated motion capture on ROS: the chair's true pose with the mocap's noise (its own
// seeded stream), as nav_msgs/Odometry on ground_truth in the mocap frame.
#include <ros/node_handle.h>
#include <ros/publisher.h>

#include <random>

#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/simulation/simulator_config.hpp"

namespace wheelchair_nav {

class GroundTruthPublisher {
 public:
  GroundTruthPublisher(ros::NodeHandle& nh, const SimulatorConfig& config);

  /// `pose` in the mocap frame, moving at `linear` m/s and `angular` rad/s.
  void publish(const ros::Time& stamp, const Pose2D& pose, double linear, double angular);

 private:
  const SimulatorConfig& config_;
  std::mt19937_64 rng_;
  ros::Publisher pub_;
};

}  // namespace wheelchair_nav
