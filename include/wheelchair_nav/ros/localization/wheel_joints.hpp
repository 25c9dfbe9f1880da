#pragma once
// The two wheel joints of a sensor_msgs/JointState (a ros_control robot's joint_state_controller)
// as encoder ticks: shared by encoder_odometry's joint_states input and the offline bag reader,
// so that both quantise the same positions to the same ticks.
#include <sensor_msgs/JointState.h>

#include <cstdint>
#include <optional>
#include <string>

namespace wheelchair_nav {

struct WheelJointPositions {
  std::optional<double> left, right;  ///< rad; empty when the joint is absent or not finite
};

/// The named joints' positions (a message may carry other joints, or only one of the two).
WheelJointPositions wheelJointPositions(const sensor_msgs::JointState& msg, const std::string& left_joint,
                                        const std::string& right_joint);

/// A wheel angle (rad) as the tick count of an encoder with `ticks_per_revolution` (> 0).
int64_t wheelAngleToTicks(double rad, uint32_t ticks_per_revolution);

}  // namespace wheelchair_nav
