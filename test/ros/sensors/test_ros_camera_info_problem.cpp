// cameraInfoProblem and CameraInfoGate: a camera_info with a NaN / Inf / non-positive focal
// length, a principal point that is not finite or outside the image, an absurd size or a
// non-finite D, R or P is refused, naming the field; the gate keeps the last good one (issue 22,
// finding 4: a NaN fx passed icp_odometry's check and its throw took the manager down).
#include <gtest/gtest.h>

#include <limits>

#include "wheelchair_nav/ros/sensors/camera_info_gate.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

sensor_msgs::CameraInfo kinect() {
  sensor_msgs::CameraInfo i;
  i.width = 640;
  i.height = 480;
  i.K = {525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1};
  i.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  i.P = {525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0};
  i.D = {0, 0, 0, 0, 0};
  return i;
}

/// The problem with `info`, expected to name `field`.
void expectRefused(const sensor_msgs::CameraInfo& info, const std::string& field) {
  const std::string why = cameraInfoProblem(info);
  EXPECT_NE(why.find(field), std::string::npos) << "expected a refusal naming '" << field << "', got '" << why << "'";
}

TEST(CameraInfoProblem, AKinectCameraInfoIsValid) {
  EXPECT_EQ(cameraInfoProblem(kinect()), "");
  sensor_msgs::CameraInfo no_projection = kinect();
  no_projection.P = {};  // P unset: only K is used
  no_projection.D.clear();
  EXPECT_EQ(cameraInfoProblem(no_projection), "");
}

TEST(CameraInfoProblem, FocalLengthsMustBeFiniteAndPositive) {
  for (double bad : {kNaN, kInf, -kInf, 0.0, -525.0}) {
    sensor_msgs::CameraInfo i = kinect();
    i.K[0] = bad;
    expectRefused(i, "fx (K[0])");
    i = kinect();
    i.K[4] = bad;
    expectRefused(i, "fy (K[4])");
  }
  sensor_msgs::CameraInfo i = kinect();
  i.K[0] = kNaN;
  EXPECT_NE(cameraInfoProblem(i).find("nan"), std::string::npos) << cameraInfoProblem(i);
}

TEST(CameraInfoProblem, PrincipalPointMustBeFiniteAndInTheImage) {
  for (double bad : {kNaN, kInf, -kInf, -1.0, 641.0}) {
    sensor_msgs::CameraInfo i = kinect();
    i.K[2] = bad;
    expectRefused(i, "cx (K[2])");
  }
  for (double bad : {kNaN, kInf, -0.5, 481.0}) {
    sensor_msgs::CameraInfo i = kinect();
    i.K[5] = bad;
    expectRefused(i, "cy (K[5])");
  }
}

TEST(CameraInfoProblem, SizeMustBeSane) {
  sensor_msgs::CameraInfo i = kinect();
  i.width = 0;
  expectRefused(i, "image size 0x480");
  i = kinect();
  i.height = 100000;
  expectRefused(i, "image size 640x100000");
}

TEST(CameraInfoProblem, EveryMatrixMustBeFinite) {
  sensor_msgs::CameraInfo i = kinect();
  i.K[1] = kNaN;  // the skew
  expectRefused(i, "K[1]");
  i = kinect();
  i.D[2] = kInf;
  expectRefused(i, "D[2]");
  i = kinect();
  i.R[4] = kNaN;
  expectRefused(i, "R[4]");
  i = kinect();
  i.P[3] = kNaN;
  expectRefused(i, "P[3]");
  i = kinect();
  i.P[0] = 0.0;
  expectRefused(i, "P[0], P[5]");
}

TEST(CameraInfoProblem, DepthImageToCloudRefusesABadCameraInfo) {
  sensor_msgs::Image image;
  image.width = 640;
  image.height = 480;
  image.encoding = "16UC1";
  image.step = 2 * 640;
  image.data.assign(image.step * 480, 0);
  sensor_msgs::CameraInfo info = kinect();
  info.K[0] = kInf;  // passed the old check (fx > 0)
  sensor_msgs::PointCloud2 cloud;
  EXPECT_NE(depthImageToCloudMsg(image, info, cloud).find("fx (K[0])"), std::string::npos);
  EXPECT_EQ(cloud.width, 0u) << "the cloud was filled";
}

TEST(CameraInfoGate, KeepsTheLastGoodOneAndSaysWhatItRefused) {
  CameraInfoGate gate;
  auto bad = boost::make_shared<sensor_msgs::CameraInfo>(kinect());
  bad->K[0] = kNaN;
  EXPECT_NE(gate.offer(bad, ros::Time(1.0)).find("fx"), std::string::npos);
  EXPECT_FALSE(gate.current()) << "a refused one was taken";
  auto good = boost::make_shared<sensor_msgs::CameraInfo>(kinect());
  EXPECT_EQ(gate.offer(good, ros::Time(2.0)), "");
  EXPECT_EQ(gate.current(), good);
  auto inf_cx = boost::make_shared<sensor_msgs::CameraInfo>(kinect());
  inf_cx->K[2] = kInf;
  EXPECT_NE(gate.offer(inf_cx, ros::Time(3.0)).find("cx"), std::string::npos);
  EXPECT_EQ(gate.current(), good) << "the last good one was not kept";
  EXPECT_EQ(gate.refusedCount(), 2u);
  EXPECT_NE(gate.lastRefusal().find("cx (K[2]) is inf"), std::string::npos) << gate.lastRefusal();
  EXPECT_TRUE(gate.recentlyRefused(ros::Time(5.0), 5.0));
  EXPECT_FALSE(gate.recentlyRefused(ros::Time(9.0), 5.0));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
