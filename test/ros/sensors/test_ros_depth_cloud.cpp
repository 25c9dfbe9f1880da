// depthImageFromMsg / depthImageToCloudMsg: sensor_msgs images into the core's DepthImage
// (16UC1 and mono16 in mm, 32FC1 in m as sent) and the pinhole back-projection
// depth_image_proc's point_cloud_xyz does, NaN where there is no return, and a clear refusal of
// images it cannot convert. It agrees with the core's depthImageToCloud (the offline path).
#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <random>

#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/ros/sensors/cloud_points.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

namespace wheelchair_nav {
namespace {

sensor_msgs::CameraInfo info(uint32_t w, uint32_t h, double f, double cx, double cy) {
  sensor_msgs::CameraInfo i;
  i.width = w;
  i.height = h;
  i.K = {f, 0, cx, 0, f, cy, 0, 0, 1};
  return i;
}

sensor_msgs::Image image16(uint32_t w, uint32_t h, const std::vector<uint16_t>& mm) {
  sensor_msgs::Image im;
  im.width = w;
  im.height = h;
  im.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  im.step = w * 2;
  im.data.resize(mm.size() * 2);
  std::memcpy(im.data.data(), mm.data(), im.data.size());
  im.header.frame_id = "cam";
  return im;
}

Eigen::Vector3f pointAt(const sensor_msgs::PointCloud2& c, uint32_t u, uint32_t v) {
  float xyz[3];
  std::memcpy(xyz, c.data.data() + v * c.row_step + u * c.point_step, sizeof xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

TEST(DepthCloud, BackProjectsMillimetresAndMarksNoReturn) {
  std::vector<uint16_t> mm(4 * 3, 0);
  mm[2 * 4 + 3] = 2000;
  sensor_msgs::PointCloud2 cloud;
  ASSERT_EQ(depthImageToCloudMsg(image16(4, 3, mm), info(4, 3, 2.0, 1.5, 1.0), cloud), "");
  EXPECT_EQ(cloudProblem(cloud), "");
  EXPECT_EQ(cloud.header.frame_id, "cam");
  EXPECT_EQ(cloud.width, 4u);
  EXPECT_EQ(cloud.height, 3u);
  const Eigen::Vector3f p = pointAt(cloud, 3, 2);
  EXPECT_FLOAT_EQ(p.z(), 2.0f);
  EXPECT_FLOAT_EQ(p.x(), 1.5f);  // 2 * (3 - 1.5) / 2
  EXPECT_FLOAT_EQ(p.y(), 1.0f);  // 2 * (2 - 1) / 2
  EXPECT_TRUE(std::isnan(pointAt(cloud, 0, 0).z()));
}

TEST(DepthCloud, MetresWithNaNAndNegativeDepths) {
  sensor_msgs::Image im;
  im.width = 3;
  im.height = 1;
  im.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  im.step = 12;
  const float depth[3] = {1.25f, std::nanf(""), -1.0f};
  im.data.resize(12);
  std::memcpy(im.data.data(), depth, 12);
  sensor_msgs::PointCloud2 cloud;
  ASSERT_EQ(depthImageToCloudMsg(im, info(3, 1, 1.0, 0.0, 0.0), cloud), "");
  EXPECT_FLOAT_EQ(pointAt(cloud, 0, 0).z(), 1.25f);
  EXPECT_TRUE(std::isnan(pointAt(cloud, 1, 0).z()));
  EXPECT_TRUE(std::isnan(pointAt(cloud, 2, 0).z()));
}

TEST(DepthCloud, RefusesWhatItCannotConvert) {
  sensor_msgs::PointCloud2 cloud;
  sensor_msgs::Image im = image16(4, 3, std::vector<uint16_t>(12, 1000));
  const sensor_msgs::CameraInfo k = info(4, 3, 2.0, 1.5, 1.0);
  sensor_msgs::Image bad = im;
  bad.encoding = "rgb8";
  EXPECT_NE(depthImageToCloudMsg(bad, k, cloud).find("encoding"), std::string::npos);
  bad = im;
  bad.data.pop_back();
  EXPECT_NE(depthImageToCloudMsg(bad, k, cloud).find("shorter"), std::string::npos);
  bad = im;
  bad.step = 3;
  EXPECT_NE(depthImageToCloudMsg(bad, k, cloud).find("step"), std::string::npos);
  EXPECT_NE(depthImageToCloudMsg(im, info(8, 6, 2.0, 1.5, 1.0), cloud).find("camera_info"), std::string::npos);
  EXPECT_NE(depthImageToCloudMsg(im, info(4, 3, 0.0, 1.5, 1.0), cloud).find("K"), std::string::npos);
  EXPECT_TRUE(cloud.data.empty());  // left alone
  bad = im;
  bad.width = bad.height = bad.step = 0;  // an empty image: an empty cloud, with matching info
  EXPECT_EQ(depthImageToCloudMsg(bad, info(0, 0, 2.0, 1.5, 1.0), cloud), "");
  EXPECT_EQ(cloud.width * cloud.height, 0u);
}

TEST(DepthCloud, ReadsImagesIntoTheCoresDepthImage) {
  sensor_msgs::Image im = image16(2, 1, {1234, 0});
  im.encoding = sensor_msgs::image_encodings::MONO16;
  DepthImage depth;
  ASSERT_EQ(depthImageFromMsg(im, depth), "");
  EXPECT_EQ(depth.values, (std::vector<uint16_t>{1234, 0}));
  EXPECT_EQ(depth.units_per_metre, 1000.0);
  im.encoding = sensor_msgs::image_encodings::TYPE_32FC1;  // the same 4 bytes: one float
  im.width = 1;
  ASSERT_EQ(depthImageFromMsg(im, depth), "");
  float z;
  std::memcpy(&z, im.data.data(), 4);
  ASSERT_EQ(depth.metres.size(), 1u);
  EXPECT_TRUE(depth.values.empty());
  EXPECT_EQ(std::memcmp(&depth.metres[0], &z, 4), 0);  // the bits as sent
  im.is_bigendian = 1;
  EXPECT_NE(depthImageFromMsg(im, depth).find("big-endian"), std::string::npos);
  EXPECT_EQ(depth.metres.size(), 1u);  // left alone
  const CameraIntrinsics k = intrinsicsFromCameraInfo(info(4, 3, 2.0, 1.5, 1.0));
  EXPECT_EQ(k.width, 4);
  EXPECT_EQ(k.height, 3);
  EXPECT_EQ(k.fx, 2.0);
  EXPECT_EQ(k.fy, 2.0);
  EXPECT_EQ(k.cx, 1.5);
  EXPECT_EQ(k.cy, 1.0);
}

TEST(DepthCloud, AgreesWithTheOfflinePath) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> value(0, 6000);
  const int w = 64, h = 48;
  DepthImage depth;
  depth.width = w;
  depth.height = h;
  for (int i = 0; i < w * h; ++i) depth.values.push_back(static_cast<uint16_t>(value(rng) < 500 ? 0 : value(rng)));
  CameraIntrinsics k;
  k.width = w;
  k.height = h;
  k.fx = k.fy = 52.5;
  k.cx = 31.5;
  k.cy = 23.5;
  const auto offline = depthImageToCloud(depth, k);
  sensor_msgs::PointCloud2 cloud;
  ASSERT_EQ(depthImageToCloudMsg(image16(w, h, depth.values), info(w, h, 52.5, 31.5, 23.5), cloud), "");
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f a = pointAt(cloud, u, v);
      const auto& b = offline->points[v * w + u];
      if (std::isnan(b.z)) {
        EXPECT_TRUE(std::isnan(a.z()));
        continue;
      }
      EXPECT_EQ(a.x(), b.x);  // one decoding: the same floats
      EXPECT_EQ(a.y(), b.y);
      EXPECT_EQ(a.z(), b.z);
    }
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
