// ObstacleCloudReader: what the controller makes of an obstacle camera's cloud. A wall ahead is
// a distance; a malformed cloud, one whose frame tf cannot place, and an all-NaN one are no view,
// each with its reason. tf2 buffer filled by hand.
#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

#include "identity_transform.hpp"
#include "wheelchair_nav/ros/control/obstacle_cloud_reader.hpp"

namespace wheelchair_nav {
namespace {

/// A 40 x 30 organised cloud in base_link (x ahead, z up): a wall at `x`, or NaN everywhere.
sensor_msgs::PointCloud2 cloud(const std::string& frame, float x, double stamp = 10.0) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame;
  msg.header.stamp = ros::Time(stamp);
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(40 * 30);
  msg.width = 40;
  msg.height = 30;
  msg.row_step = msg.width * msg.point_step;
  sensor_msgs::PointCloud2Iterator<float> px(msg, "x"), py(msg, "y"), pz(msg, "z");
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u, ++px, ++py, ++pz) {
      *px = x;
      *py = -0.3f + 0.015f * static_cast<float>(u);
      *pz = 0.2f + 0.03f * static_cast<float>(v);
    }
  return msg;
}

class ObstacleCloudReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    buffer.setTransform(testing_tf::identityTransform("base_link", "camera"), "test", true);
    config.obstacle_stride = 1;
  }
  tf2_ros::Buffer buffer;
  BaseControllerNodeConfig config;
};

TEST_F(ObstacleCloudReaderTest, AWallAheadIsADistance) {
  ObstacleCloudReader reader(config);
  const ObstacleCloudReader::Reading r = reader.read(cloud("camera", 0.75f), buffer, 10.0);
  EXPECT_EQ(r.refused, "");
  EXPECT_NEAR(r.distance, 0.30, 1e-6);  // 0.75 m from base_link, the footprint's front at 0.45 m
  EXPECT_TRUE(std::isinf(reader.read(cloud("camera", 3.0f), buffer, 10.0).distance));  // beyond stop_distance
}

TEST_F(ObstacleCloudReaderTest, WhatIsNoViewSaysWhy) {
  ObstacleCloudReader reader(config);
  sensor_msgs::PointCloud2 truncated = cloud("camera", 0.75f);
  truncated.data.resize(10);
  const ObstacleCloudReader::Reading bad = reader.read(truncated, buffer, 10.0);
  EXPECT_TRUE(bad.malformed);
  EXPECT_EQ(bad.refused.rfind("malformed: ", 0), 0u) << bad.refused;
  const ObstacleCloudReader::Reading lost = reader.read(cloud("nowhere", 0.75f), buffer, 10.0);
  EXPECT_FALSE(lost.malformed);
  EXPECT_EQ(lost.refused.rfind("not placed: ", 0), 0u) << lost.refused;
  const ObstacleCloudReader::Reading blind = reader.read(cloud("camera", std::nanf("")), buffer, 10.0);
  EXPECT_EQ(blind.refused, "0% valid points (needs 10%): a blind or covered camera?");
  EXPECT_TRUE(std::isinf(blind.distance));
  EXPECT_EQ(reader.read(cloud("camera", 0.8f, 15.0), buffer, 10.0).refused, "stamped 5.00 s in the future");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
