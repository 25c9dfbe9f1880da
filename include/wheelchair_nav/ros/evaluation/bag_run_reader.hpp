#pragma once
// Reads a recorded run (encoders or wheel joint states, depth images, camera info, the camera's
// extrinsic from /tf_static and /tf, ground truth) from a bag into the core's RecordedRun, for
// the offline tools.
#include <cstdint>
#include <string>

#include "wheelchair_nav/evaluation/recorded_run.hpp"

namespace wheelchair_nav {

enum class EncoderInput { kWheelEncoders, kJointStates };

/// "wheel_encoders" or "joint_states" (encoder_odometry's `input`); throws std::invalid_argument.
EncoderInput parseEncoderInput(const std::string& name);

struct BagRunTopics {
  EncoderInput encoder_input = EncoderInput::kWheelEncoders;
  std::string encoders = "wheel_encoders";
  // With kJointStates: sensor_msgs/JointState with the two wheels' positions (rad), quantised to
  // joint_ticks_per_revolution (the chair profile's) as encoder_odometry does.
  std::string joint_states = "joint_states";
  std::string left_wheel_joint = "left_wheel_joint", right_wheel_joint = "right_wheel_joint";
  uint32_t joint_ticks_per_revolution = 0;
  std::string depth = "odom_camera/depth/image_raw";
  std::string camera_info = "odom_camera/depth/camera_info";
  std::string truth = "ground_truth";
  std::string base_frame = "base_link";
};

/// Topics match with or without a leading '/'. Depth images are decoded as the nodelets decode
/// them (depthImageFromMsg: 16UC1 millimetres, 32FC1 metres kept as they are). Throws
/// std::runtime_error naming what is missing (no encoder readings, no depth, no camera_info, no
/// extrinsic base_frame -> depth frame in /tf_static or /tf, see CameraMountChain) or unreadable
/// (a depth image's encoding, byte order or size).
RecordedRun readBagRun(const std::string& path, const BagRunTopics& topics = {});

}  // namespace wheelchair_nav
