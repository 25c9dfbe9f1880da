// readBagRun: a bag written here with the topics of launch/record.launch reads back into the
// RecordedRun the offline tools use (encoders or joint states; the extrinsic from /tf_static or
// /tf, among the odometry's own transforms); what is missing is named.
#include <gtest/gtest.h>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/ros/evaluation/bag_run_reader.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"

namespace wheelchair_nav {
namespace {

struct BagContents {
  bool with_extrinsic = true;
  std::string encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  // The mount on /tf with every reading (a driver's), among odom -> base_link and map -> odom.
  bool extrinsic_on_tf = false;
  double mount_drift_m = 0.0;  // per reading, on /tf
  bool joint_states = false;   // the wheels as sensor_msgs/JointState instead of WheelEncoders
};

constexpr uint32_t kTicksPerRevolution = 4096;

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double x, double z,
                                          double yaw = 0.0) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.z = z;
  t.transform.rotation.z = std::sin(yaw / 2.0);
  t.transform.rotation.w = std::cos(yaw / 2.0);
  return t;
}

tf2_msgs::TFMessage mountTransforms(double x_offset) {
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transform("base_link", "odom_camera_link", 0.3 + x_offset, 1.1));
  geometry_msgs::TransformStamped t = transform("odom_camera_link", "odom_camera_depth_optical_frame", 0.0, 0.0);
  t.transform.rotation.x = -0.5, t.transform.rotation.y = 0.5, t.transform.rotation.z = -0.5, t.transform.rotation.w = 0.5;
  tf.transforms.push_back(t);
  return tf;
}

std::string writeBag(const BagContents& c) {
  const std::string path = testing::TempDir() + "/run_" + std::to_string(::getpid()) + ".bag";
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (c.with_extrinsic && !c.extrinsic_on_tf) bag.write("/tf_static", ros::Time(1.0), mountTransforms(0.0));
  for (int k = 0; k < 3; ++k) {
    const ros::Time stamp(1.0 + 0.01 * k);
    if (c.joint_states) {
      sensor_msgs::JointState other;  // another joint in a message of its own: ignored
      other.header.stamp = stamp;
      other.name = {"arm_joint"};
      other.position = {0.1 * k};
      bag.write("joint_states", stamp, other);
      sensor_msgs::JointState js;
      js.header.stamp = stamp;
      js.name = {"arm_joint", "right_wheel_joint", "left_wheel_joint"};
      js.position = {0.1 * k, 2.0 * M_PI * (-7 * k) / kTicksPerRevolution, 2.0 * M_PI * (100 * k + 0.4) / kTicksPerRevolution};
      bag.write("joint_states", stamp, js);
    } else {
      WheelEncoders e;
      e.header.stamp = stamp;
      e.left_ticks = 100 * k;
      e.right_ticks = -7 * k;
      e.ticks_per_revolution = kTicksPerRevolution;
      bag.write("wheel_encoders", stamp, e);
    }
    if (c.extrinsic_on_tf) {
      tf2_msgs::TFMessage tf = c.with_extrinsic ? mountTransforms(c.mount_drift_m * k) : tf2_msgs::TFMessage();
      for (auto& t : tf.transforms) t.header.stamp = stamp;
      // The odometry's transforms, moving: never part of the mount.
      tf.transforms.push_back(transform("odom", "base_link", 0.5 * k, 0.0, 0.3 * k));
      tf.transforms.push_back(transform("map", "odom", -0.2 * k, 0.0, -0.1 * k));
      for (auto& t : tf.transforms) t.header.stamp = stamp;
      bag.write("/tf", stamp, tf);
    }
    nav_msgs::Odometry truth;
    truth.header.stamp = stamp;
    truth.pose.pose.position.x = 0.5 * k;
    truth.pose.pose.orientation.z = std::sin(0.05 * k);
    truth.pose.pose.orientation.w = std::cos(0.05 * k);
    bag.write("ground_truth", stamp, truth);
  }
  sensor_msgs::CameraInfo info;
  info.header.stamp = ros::Time(1.0);
  info.width = 2;
  info.height = 1;
  info.K = {500.0, 0.0, 0.5, 0.0, 510.0, 0.25, 0.0, 0.0, 1.0};
  bag.write("odom_camera/depth/camera_info", ros::Time(1.0), info);
  sensor_msgs::Image img;
  img.header.stamp = ros::Time(1.02);
  img.header.frame_id = "odom_camera_depth_optical_frame";
  img.width = 2;
  img.height = 1;
  img.encoding = c.encoding;
  if (c.encoding == sensor_msgs::image_encodings::TYPE_32FC1) {
    const float values[2] = {1.2344f, std::numeric_limits<float>::quiet_NaN()};  // sub-millimetre
    img.step = 8;
    img.data.resize(8);
    std::memcpy(img.data.data(), values, 8);
  } else {
    const uint16_t values[2] = {1234, 0};
    img.step = 4;
    img.data.resize(4);
    std::memcpy(img.data.data(), values, 4);
  }
  bag.write("odom_camera/depth/image_raw", img.header.stamp, img);
  bag.close();
  return path;
}

TEST(BagRunReader, ReadsWhatRecordLaunchRecords) {
  const std::string path = writeBag({});
  const RecordedRun run = readBagRun(path);
  ASSERT_EQ(run.encoders.size(), 3u);
  EXPECT_EQ(run.encoders[2].left_ticks, 200);
  EXPECT_EQ(run.encoders[2].right_ticks, -14);
  EXPECT_EQ(run.encoders[2].ticks_per_revolution, 4096u);
  EXPECT_NEAR(run.encoders[1].t, 1.01, 1e-9);
  ASSERT_EQ(run.truth.size(), 3u);
  EXPECT_NEAR(run.truth[2].pose.x, 1.0, 1e-12);
  EXPECT_NEAR(run.truth[2].pose.yaw, 0.2, 1e-9);
  ASSERT_EQ(run.frames.size(), 1u);
  EXPECT_EQ(run.frames[0].depth.values[0], 1234);
  EXPECT_EQ(run.frames[0].depth.values[1], 0);
  EXPECT_DOUBLE_EQ(run.intrinsics.fy, 510.0);
  EXPECT_DOUBLE_EQ(run.intrinsics.cy, 0.25);
  // base_link -> optical through the link frame: the optical z axis looks along base x.
  EXPECT_NEAR(run.T_base_camera.translation().x(), 0.3, 1e-12);
  EXPECT_NEAR(run.T_base_camera.translation().z(), 1.1, 1e-12);
  EXPECT_NEAR((run.T_base_camera.linear() * Eigen::Vector3d::UnitZ()).x(), 1.0, 1e-9);
  std::remove(path.c_str());
}

TEST(BagRunReader, ConvertsFloatDepthInMetres) {
  BagContents c;
  c.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  const std::string path = writeBag(c);
  const RecordedRun run = readBagRun(path);
  // Kept in metres as the nodelets see them: not rounded to whole millimetres.
  const DepthImage& depth = run.frames.at(0).depth;
  EXPECT_TRUE(depth.values.empty());
  ASSERT_EQ(depth.metres.size(), 2u);
  EXPECT_EQ(depth.metres[0], 1.2344f);
  const DepthMetres metres(depth);
  EXPECT_EQ(metres[0], 1.2344f);
  EXPECT_TRUE(std::isnan(metres[1]));  // NaN: no return
  std::remove(path.c_str());
}

TEST(BagRunReader, NamesAMissingExtrinsicAndABadEncoding) {
  BagContents c;
  c.with_extrinsic = false;
  std::string path = writeBag(c);
  try {
    readBagRun(path);
    ADD_FAILURE() << "no error without the extrinsic";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no extrinsic base_link -> odom_camera_depth_optical_frame"), std::string::npos) << e.what();
  }
  c = BagContents{};
  c.encoding = "rgb8";
  path = writeBag(c);
  EXPECT_THROW(readBagRun(path), std::runtime_error);
  EXPECT_THROW(readBagRun("/nonexistent.bag"), std::runtime_error);
  std::remove(path.c_str());
}


void expectDefaultMount(const RecordedRun& run) {
  EXPECT_NEAR(run.T_base_camera.translation().x(), 0.3, 1e-12);
  EXPECT_NEAR(run.T_base_camera.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(run.T_base_camera.translation().z(), 1.1, 1e-12);
  EXPECT_NEAR((run.T_base_camera.linear() * Eigen::Vector3d::UnitZ()).x(), 1.0, 1e-9);
}

TEST(BagRunReader, TakesTheMountFromTfAndNotTheOdometrysTransforms) {
  BagContents c;
  c.extrinsic_on_tf = true;
  const std::string path = writeBag(c);
  expectDefaultMount(readBagRun(path));
  std::remove(path.c_str());
}

TEST(BagRunReader, RefusesAMountThatMovesOnTfAndFindsNoneInTheOdometrysTransforms) {
  BagContents c;
  c.extrinsic_on_tf = true;
  c.mount_drift_m = 0.01;
  std::string path = writeBag(c);
  try {
    readBagRun(path);
    ADD_FAILURE() << "no error for a moving mount";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("base_link -> odom_camera_link on /tf moved by 0.0200 m"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
  // Only the odometry's transforms on /tf: base_link's parent is no extrinsic of the camera.
  c = BagContents{};
  c.extrinsic_on_tf = true;
  c.with_extrinsic = false;
  path = writeBag(c);
  EXPECT_THROW(readBagRun(path), std::runtime_error);
  std::remove(path.c_str());
}

TEST(BagRunReader, ReadsWheelJointStatesAsTicks) {
  BagContents c;
  c.joint_states = true;
  const std::string path = writeBag(c);
  BagRunTopics topics;
  topics.encoder_input = EncoderInput::kJointStates;
  topics.joint_ticks_per_revolution = kTicksPerRevolution;
  const RecordedRun run = readBagRun(path, topics);
  ASSERT_EQ(run.encoders.size(), 3u);  // the arm-only messages are not readings
  EXPECT_EQ(run.encoders[2].left_ticks, 200);  // 200.4 ticks quantised
  EXPECT_EQ(run.encoders[2].right_ticks, -14);
  EXPECT_EQ(run.encoders[2].ticks_per_revolution, kTicksPerRevolution);
  EXPECT_NEAR(run.encoders[1].t, 1.01, 1e-9);

  topics.left_wheel_joint = "front_left_wheel";
  try {
    readBagRun(path, topics);
    ADD_FAILURE() << "no error without the named joints";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no JointState with both 'front_left_wheel' and 'right_wheel_joint' on "
                                         "'joint_states' (3 with only one)"), std::string::npos) << e.what();
  }
  topics.joint_ticks_per_revolution = 0;
  EXPECT_THROW(readBagRun(path, topics), std::runtime_error);
  // Read as counters, the error points at the joint states the bag has.
  try {
    readBagRun(path);
    ADD_FAILURE() << "no error without WheelEncoders";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it has 6 messages on 'joint_states'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parseEncoderInput("joint_states"), EncoderInput::kJointStates);
  EXPECT_THROW(parseEncoderInput("counters"), std::invalid_argument);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
