#pragma once
// A camera calibration in the YAML format of ROS's camera_calibration (camera_info files:
// image_width, image_height, camera_matrix, distortion_model, distortion_coefficients,
// rectification_matrix, projection_matrix), read without camera_info_manager.
#include <array>
#include <string>
#include <vector>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"

namespace wheelchair_nav {

struct CameraCalibration {
  CameraIntrinsics intrinsics;  ///< image size and K
  std::string distortion_model = "plumb_bob";
  std::vector<double> distortion;                  ///< D; empty: none given (zeros)
  std::array<double, 9> rectification{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R, row-major
  std::array<double, 12> projection{};             ///< P, row-major; all zero: from K
  bool has_projection = false;
};

/// Throws std::runtime_error naming the file and the key (missing, malformed, or absurd:
/// non-positive size or focal length).
CameraCalibration loadCameraCalibrationYaml(const std::string& path);
CameraCalibration parseCameraCalibrationYaml(const std::string& yaml_text, const std::string& source = "<string>");

}  // namespace wheelchair_nav
