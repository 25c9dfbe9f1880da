// The Kinect driver's parameters (readKinectDriverConfig, here through YamlParamReader): the
// launch file's defaults, fakenect's 11-bit-only replay, and failures naming the parameter.
#include <gtest/gtest.h>

#include <fstream>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/sensors/kinect/kinect_driver_config.hpp"
#include "validation_expectations.hpp"

namespace wheelchair_nav {
namespace {

KinectDriverConfig readYaml(const std::string& yaml, bool under_fakenect = false) {
  const std::string path = testing::TempDir() + "/kinect_driver_params.yaml";
  std::ofstream(path) << yaml;
  return readKinectDriverConfig(YamlParamReader(path), under_fakenect);
}

void expectFailureNaming(const std::string& yaml, const std::string& parameter, bool under_fakenect = false) {
  test::expectReadRefusesNaming([under_fakenect](const std::string& y) { readYaml(y, under_fakenect); }, yaml, parameter);
}

TEST(KinectDriverConfig, Defaults) {
  const KinectDriverConfig c = readYaml("{}\n");
  EXPECT_EQ(c.camera, "odom_camera");
  EXPECT_EQ(c.frame_id, "odom_camera_depth_optical_frame");
  EXPECT_EQ(c.link_frame, "odom_camera_link");
  EXPECT_EQ(c.depth_format, KinectDepthFormat::kMillimetres);
  EXPECT_EQ(c.encoding, DepthImageEncoding::kMillimetres16UC1);
  EXPECT_EQ(c.calibration.intrinsics.width, kinectV1DepthIntrinsics().width);
  EXPECT_EQ(c.calibration_source, "factory Kinect v1 depth intrinsics");
}

TEST(KinectDriverConfig, FramesFollowTheCamera) {
  const KinectDriverConfig c = readYaml("camera: obstacle_camera\nencoding: 32FC1\ndepth_format: 11bit\n");
  EXPECT_EQ(c.frame_id, "obstacle_camera_depth_optical_frame");
  EXPECT_EQ(c.encoding, DepthImageEncoding::kMetres32FC1);
  EXPECT_EQ(c.depth_format, KinectDepthFormat::kRaw11Bit);
}

TEST(KinectDriverConfig, BadValuesNameTheParameter) {
  expectFailureNaming("depth_format: mm\n", "depth_format", true);  // fakenect has no mm mode
  EXPECT_EQ(readYaml("depth_format: 11bit\n", true).depth_format, KinectDepthFormat::kRaw11Bit);
  expectFailureNaming("device_index: -1\n", "device_index");
  expectFailureNaming("encoding: 8UC1\n", "encoding");
  expectFailureNaming("link_frame: x\nframe_id: x\n", "frame_id");
  expectFailureNaming("camera: rear_camera\nchair_file: " + std::string(WHEELCHAIR_NAV_SOURCE_DIR) +
                          "/config/chairs/paper.yaml\n",
                      "camera");
  expectFailureNaming("camera_info_url: file:///nonexistent.yaml\n", "camera_info_url");
  expectFailureNaming("frame_timeout: 0\n", "frame_timeout");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
