#include "wheelchair_nav/sensors/camera_calibration_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/yaml_map_reader.hpp"

namespace wheelchair_nav {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& why) {
  throw std::runtime_error(source + ": " + key + ": " + why);
}

/// A {rows, cols, data} matrix of the expected shape.
std::vector<double> matrix(const YAML::Node& root, const std::string& key, int rows, int cols, const std::string& source,
                           bool any_cols = false) {
  const YAML::Node m = root[key];
  if (!m || !m.IsMap()) fail(source, key, "missing (a map with rows, cols, data)");
  try {
    const int r = m["rows"].as<int>();
    const int c = m["cols"].as<int>();
    const std::vector<double> data = m["data"].as<std::vector<double>>();
    if (r != rows || (!any_cols && c != cols))
      fail(source, key, "must be " + std::to_string(rows) + " x " + (any_cols ? std::string("n") : std::to_string(cols)) +
                            ", got " + std::to_string(r) + " x " + std::to_string(c));
    if (static_cast<int>(data.size()) != r * c)
      fail(source, key, "data has " + std::to_string(data.size()) + " values, rows x cols = " + std::to_string(r * c));
    for (double v : data)
      if (!std::isfinite(v)) fail(source, key, "values must be finite");
    return data;
  } catch (const YAML::Exception& e) {
    fail(source, key, std::string("malformed: ") + e.what());
  }
}

}  // namespace

CameraCalibration parseCameraCalibrationYaml(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = parseYaml(yaml_text, source + ": not YAML: ");
  if (!root.IsMap()) throw std::runtime_error(source + ": not a camera calibration (a map)");
  CameraCalibration c;
  for (const char* key : {"image_width", "image_height"}) {
    int v = 0;
    try {
      if (!root[key]) fail(source, key, "missing");
      v = root[key].as<int>();
    } catch (const YAML::Exception& e) {
      fail(source, key, "must be an integer");
    }
    if (v <= 0) fail(source, key, "must be > 0");
    (std::string(key) == "image_width" ? c.intrinsics.width : c.intrinsics.height) = v;
  }
  const std::vector<double> K = matrix(root, "camera_matrix", 3, 3, source);
  if (!(K[0] > 0.0) || !(K[4] > 0.0)) fail(source, "camera_matrix", "focal lengths (data[0], data[4]) must be > 0");
  c.intrinsics.fx = K[0];
  c.intrinsics.cx = K[2];
  c.intrinsics.fy = K[4];
  c.intrinsics.cy = K[5];
  if (root["distortion_model"]) c.distortion_model = root["distortion_model"].as<std::string>();
  if (root["distortion_coefficients"]) c.distortion = matrix(root, "distortion_coefficients", 1, 0, source, true);
  if (root["rectification_matrix"]) {
    const std::vector<double> R = matrix(root, "rectification_matrix", 3, 3, source);
    std::copy(R.begin(), R.end(), c.rectification.begin());
  }
  if (root["projection_matrix"]) {
    const std::vector<double> P = matrix(root, "projection_matrix", 3, 4, source);
    std::copy(P.begin(), P.end(), c.projection.begin());
    c.has_projection = true;
  }
  return c;
}

CameraCalibration loadCameraCalibrationYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parseCameraCalibrationYaml(text.str(), path);
}

}  // namespace wheelchair_nav
