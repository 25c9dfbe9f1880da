#include "wheelchair_nav/ros/simulation/simulated_encoder_publisher.hpp"

#include <sensor_msgs/JointState.h>

#include <cmath>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"

namespace wheelchair_nav {

SimulatedEncoderPublisher::SimulatedEncoderPublisher(ros::NodeHandle& nh, const SimulatorConfig& config)
    : config_(config) {
  if (config_.publish_wheel_encoders) encoder_pub_ = nh.advertise<WheelEncoders>("wheel_encoders", 50);
  if (config_.publish_joint_states) joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 50);
}

void SimulatedEncoderPublisher::publishJointStates(const SimulatedEncoderReading& reading) {
  if (!config_.publish_joint_states) return;
  auto msg = boost::make_shared<sensor_msgs::JointState>();
  msg->header.stamp = ros::Time(reading.stamp);
  msg->name = {config_.left_wheel_joint, config_.right_wheel_joint};
  const double rad_per_tick = 2.0 * M_PI / config_.platform.ticks_per_revolution;
  const int64_t left = reading.left_ticks + config_.encoder_initial_ticks;
  const int64_t right = reading.right_ticks + config_.encoder_initial_ticks;
  msg->position = {rad_per_tick * static_cast<double>(left), rad_per_tick * static_cast<double>(right)};
  joint_state_pub_.publish(msg);
}

void SimulatedEncoderPublisher::publishCounters(const std::vector<SimulatedEncoderReading>& readings) {
  if (!config_.publish_wheel_encoders) return;
  const int bits = config_.encoder_counter_bits;
  for (const SimulatedEncoderReading& reading : readings) {
    auto msg = boost::make_shared<WheelEncoders>();
    msg->header.stamp = ros::Time(reading.stamp);
    msg->header.frame_id = config_.base_frame;
    const int64_t left = reading.left_ticks + config_.encoder_initial_ticks;
    const int64_t right = reading.right_ticks + config_.encoder_initial_ticks;
    // The hardware reports the low `bits` bits; the int32 field carries them two's-complement.
    msg->left_ticks = static_cast<int32_t>(static_cast<uint32_t>(wrapTicks(left, bits)));
    msg->right_ticks = static_cast<int32_t>(static_cast<uint32_t>(wrapTicks(right, bits)));
    msg->ticks_per_revolution = static_cast<uint32_t>(config_.platform.ticks_per_revolution);
    encoder_pub_.publish(msg);
  }
}

}  // namespace wheelchair_nav
