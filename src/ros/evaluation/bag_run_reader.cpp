#include "wheelchair_nav/ros/evaluation/bag_run_reader.hpp"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>

#include <stdexcept>
#include <utility>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/ros/sensors/camera_mount_chain.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"
#include "wheelchair_nav/ros/localization/wheel_joints.hpp"

namespace wheelchair_nav {
namespace {

std::string bare(const std::string& topic) { return !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic; }

}  // namespace

EncoderInput parseEncoderInput(const std::string& name) {
  if (name == "wheel_encoders") return EncoderInput::kWheelEncoders;
  if (name == "joint_states") return EncoderInput::kJointStates;
  throw std::invalid_argument("encoder input must be wheel_encoders or joint_states, got '" + name + "'");
}

RecordedRun readBagRun(const std::string& path, const BagRunTopics& topics) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const bool joint_states = topics.encoder_input == EncoderInput::kJointStates;
  if (joint_states && topics.joint_ticks_per_revolution == 0)
    throw std::runtime_error("joint_states input needs ticks_per_revolution > 0 (the chair profile's: the "
                             "resolution the wheel angles are quantised to)");
  RecordedRun run;
  CameraMountChain mounts;
  std::string depth_frame;
  bool have_info = false;
  size_t other_encoder_messages = 0, one_wheel_joint_states = 0;  // for the error when none is usable
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    const std::string topic = bare(m.getTopic());
    if (topic == bare(joint_states ? topics.encoders : topics.joint_states)) {
      ++other_encoder_messages;
    } else if (!joint_states && topic == bare(topics.encoders)) {
      if (auto e = m.instantiate<WheelEncoders>())
        run.encoders.push_back({e->header.stamp.toSec(), e->left_ticks, e->right_ticks, e->ticks_per_revolution});
    } else if (joint_states && topic == bare(topics.joint_states)) {
      if (auto js = m.instantiate<sensor_msgs::JointState>()) {
        const WheelJointPositions w = wheelJointPositions(*js, topics.left_wheel_joint, topics.right_wheel_joint);
        const uint32_t tpr = topics.joint_ticks_per_revolution;
        if (w.left && w.right)
          run.encoders.push_back({js->header.stamp.toSec(), wheelAngleToTicks(*w.left, tpr),
                                  wheelAngleToTicks(*w.right, tpr), tpr});
        else if (w.left || w.right)
          ++one_wheel_joint_states;
      }
    } else if (topic == bare(topics.depth)) {
      if (auto img = m.instantiate<sensor_msgs::Image>()) {
        RecordedDepthFrame frame{img->header.stamp.toSec(), {}};
        if (const std::string problem = depthImageFromMsg(*img, frame.depth); !problem.empty())
          throw std::runtime_error(path + ": depth image at " + std::to_string(frame.t) + " on '" + topics.depth +
                                   "': " + problem);
        run.frames.push_back(std::move(frame));
        depth_frame = img->header.frame_id;
      }
    } else if (topic == bare(topics.camera_info) && !have_info) {
      if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) {
        run.intrinsics = intrinsicsFromCameraInfo(*info);
        have_info = cameraInfoProblem(*info).empty();  // a NaN or Inf one: the next
      }
    } else if (topic == bare(topics.truth)) {
      if (auto odom = m.instantiate<nav_msgs::Odometry>()) {
        const auto& p = odom->pose.pose;
        tf2::Quaternion q(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w);
        run.truth.push_back({odom->header.stamp.toSec(), Pose2D{p.position.x, p.position.y, tf2::getYaw(q)}});
      }
    } else if (topic == "tf_static" || topic == "tf") {
      if (auto tfm = m.instantiate<tf2_msgs::TFMessage>())
        for (const auto& t : tfm->transforms) mounts.add(t, topic == "tf_static");
    }
  }
  if (run.encoders.empty()) {
    const std::string other = other_encoder_messages == 0 ? ""
        : " (it has " + std::to_string(other_encoder_messages) + " messages on '" +
              (joint_states ? topics.encoders : topics.joint_states) + "': the other encoder input)";
    if (!joint_states) throw std::runtime_error(path + ": no WheelEncoders on '" + topics.encoders + "'" + other);
    throw std::runtime_error(path + ": no JointState with both '" + topics.left_wheel_joint + "' and '" +
                             topics.right_wheel_joint + "' on '" + topics.joint_states + "'" +
                             (one_wheel_joint_states ? " (" + std::to_string(one_wheel_joint_states) + " with only one)" : "") +
                             other);
  }
  if (run.frames.empty()) throw std::runtime_error(path + ": no depth images on '" + topics.depth + "'");
  if (!have_info) throw std::runtime_error(path + ": no valid camera_info on '" + topics.camera_info + "'");
  try {
    run.T_base_camera = mounts.lookup(topics.base_frame, depth_frame);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": no extrinsic " + topics.base_frame + " -> " + depth_frame + ": " + e.what());
  }
  return run;
}

}  // namespace wheelchair_nav
