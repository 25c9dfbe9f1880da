#pragma once
// The simulated wheel encoders on ROS: counters (wheelchair_nav/WheelEncoders, wrapped to the
// hardware's width) and/or wheel angles (sensor_msgs/JointState, as ros_control publishes them).
#include <ros/node_handle.h>
#include <ros/publisher.h>

#include <vector>

#include "wheelchair_nav/simulation/fault_injector.hpp"
#include "wheelchair_nav/simulation/simulator_config.hpp"

namespace wheelchair_nav {

class SimulatedEncoderPublisher {
 public:
  /// Advertises wheel_encoders and/or joint_states, as `config` says (encoder_output).
  SimulatedEncoderPublisher(ros::NodeHandle& nh, const SimulatorConfig& config);

  /// The reading as wheel angles (unwrapped), when joint states are on.
  void publishJointStates(const SimulatedEncoderReading& reading);
  /// The readings as counters, in this order, when wheel encoders are on.
  void publishCounters(const std::vector<SimulatedEncoderReading>& readings);

 private:
  const SimulatorConfig& config_;
  ros::Publisher encoder_pub_, joint_state_pub_;
};

}  // namespace wheelchair_nav
