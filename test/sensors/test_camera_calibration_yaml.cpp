// Camera calibration files (camera_calibration's YAML): a full file, the optional blocks, and
// errors naming the file and key.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "wheelchair_nav/sensors/camera_calibration_yaml.hpp"

using namespace wheelchair_nav;

namespace {
const std::string kFull = R"(image_width: 640
image_height: 480
camera_name: depth_B00364725109104B
camera_matrix: {rows: 3, cols: 3, data: [580.1, 0, 314.2, 0, 581.3, 242.7, 0, 0, 1]}
distortion_model: plumb_bob
distortion_coefficients: {rows: 1, cols: 5, data: [-0.08, 0.21, 0.001, -0.002, 0]}
rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
projection_matrix: {rows: 3, cols: 4, data: [570.0, 0, 313.0, 0, 0, 571.0, 243.0, 0, 0, 0, 1, 0]}
)";

std::string errorOf(const std::string& yaml) {
  try {
    parseCameraCalibrationYaml(yaml, "cal.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CameraCalibrationYaml, FullFile) {
  const CameraCalibration c = parseCameraCalibrationYaml(kFull);
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.intrinsics.height, 480);
  EXPECT_DOUBLE_EQ(c.intrinsics.fx, 580.1);
  EXPECT_DOUBLE_EQ(c.intrinsics.fy, 581.3);
  EXPECT_DOUBLE_EQ(c.intrinsics.cx, 314.2);
  EXPECT_DOUBLE_EQ(c.intrinsics.cy, 242.7);
  EXPECT_EQ(c.distortion_model, "plumb_bob");
  ASSERT_EQ(c.distortion.size(), 5u);
  EXPECT_DOUBLE_EQ(c.distortion[1], 0.21);
  ASSERT_TRUE(c.has_projection);
  EXPECT_DOUBLE_EQ(c.projection[0], 570.0);
  EXPECT_DOUBLE_EQ(c.projection[6], 243.0);
}

TEST(CameraCalibrationYaml, OnlySizeAndCameraMatrix) {
  const CameraCalibration c = parseCameraCalibrationYaml(
      "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [575, 0, 320, 0, 575, 240, 0, 0, 1]}\n");
  EXPECT_TRUE(c.distortion.empty());
  EXPECT_FALSE(c.has_projection);
  EXPECT_EQ(c.rectification[0], 1.0);
  EXPECT_EQ(c.rectification[4], 1.0);
}

TEST(CameraCalibrationYaml, ErrorsNameFileAndKey) {
  EXPECT_NE(errorOf("image_height: 480\n").find("cal.yaml: image_width: missing"), std::string::npos);
  EXPECT_NE(errorOf("image_width: -1\nimage_height: 480\n").find("image_width: must be > 0"), std::string::npos);
  EXPECT_NE(errorOf("image_width: 640\nimage_height: 480\n").find("camera_matrix: missing"), std::string::npos);
  EXPECT_NE(errorOf("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1, 2]}\n")
                .find("camera_matrix: data has 2 values"),
            std::string::npos);
  EXPECT_NE(errorOf("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [0, 0, 320, 0, 575, "
                    "240, 0, 0, 1]}\n")
                .find("focal lengths"),
            std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("not a camera calibration"), std::string::npos);
  EXPECT_THROW(loadCameraCalibrationYaml("/nonexistent/cal.yaml"), std::runtime_error);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
