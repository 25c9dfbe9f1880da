// readBagRun: a bag written here with the topics of launch/record.launch reads back into the
// RecordedRun the offline tools use; what is missing is named.
#include <gtest/gtest.h>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/ros/bag_run_reader.hpp"

namespace wheelchair_nav {
namespace {

struct BagContents {
  bool with_extrinsic = true;
  std::string encoding = sensor_msgs::image_encodings::TYPE_16UC1;
};

std::string writeBag(const BagContents& c) {
  const std::string path = testing::TempDir() + "/run_" + std::to_string(::getpid()) + ".bag";
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (c.with_extrinsic) {
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped t;
    t.header.frame_id = "base_link";
    t.child_frame_id = "odom_camera_link";
    t.transform.translation.x = 0.3;
    t.transform.translation.z = 1.1;
    t.transform.rotation.w = 1.0;
    tf.transforms.push_back(t);
    t.header.frame_id = "odom_camera_link";
    t.child_frame_id = "odom_camera_depth_optical_frame";
    t.transform.translation.x = t.transform.translation.z = 0.0;
    t.transform.rotation.x = -0.5, t.transform.rotation.y = 0.5, t.transform.rotation.z = -0.5, t.transform.rotation.w = 0.5;
    tf.transforms.push_back(t);
    bag.write("/tf_static", ros::Time(1.0), tf);
  }
  for (int k = 0; k < 3; ++k) {
    const ros::Time stamp(1.0 + 0.01 * k);
    WheelEncoders e;
    e.header.stamp = stamp;
    e.left_ticks = 100 * k;
    e.right_ticks = -7 * k;
    e.ticks_per_revolution = 4096;
    bag.write("wheel_encoders", stamp, e);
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
    const float values[2] = {1.234f, std::numeric_limits<float>::quiet_NaN()};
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
  EXPECT_EQ(run.frames.at(0).depth.values[0], 1234);
  EXPECT_EQ(run.frames.at(0).depth.values[1], 0);  // NaN: no return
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

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
