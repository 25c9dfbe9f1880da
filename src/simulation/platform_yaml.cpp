#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {
namespace {

class PlatformYamlReader {
 public:
  PlatformYamlReader(const YAML::Node& root, std::string source) : root_(root), source_(std::move(source)) {}

  PlatformModel read() {
    if (!root_.IsMap()) fail("", "the file must be a YAML map");
    PlatformModel m;
    num(root_, "wheel_radius", m.wheel_radius_m);
    num(root_, "wheelbase", m.wheelbase_m);
    double tpr = m.ticks_per_revolution;
    num(root_, "ticks_per_revolution", tpr);
    if (tpr != std::floor(tpr)) fail("ticks_per_revolution", "must be a whole number");
    m.ticks_per_revolution = static_cast<int>(tpr);
    num(root_, "left_radius_scale", m.left_radius_scale);
    num(root_, "right_radius_scale", m.right_radius_scale);
    num(root_, "wheelbase_scale", m.wheelbase_scale);
    num(root_, "caster_turn_bias_deg", m.caster_turn_bias_deg);
    num(root_, "caster_turn_sigma_deg", m.caster_turn_sigma_deg);
    num(root_, "caster_settle_time", m.caster_settle_time);
    num(root_, "slip_variance_per_m", m.slip_variance_per_m);
    DriveLimits& l = m.limits;
    num(root_, "max_linear_velocity", l.max_linear_velocity);
    num(root_, "max_angular_velocity", l.max_angular_velocity);
    num(root_, "max_linear_acceleration", l.max_linear_acceleration);
    num(root_, "max_angular_acceleration", l.max_angular_acceleration);
    num(root_, "lag_time_constant", l.lag_time_constant);
    num(root_, "deadband_linear", l.deadband_linear);
    num(root_, "deadband_angular", l.deadband_angular);
    num(root_, "command_timeout", l.command_timeout);
    readCameras(m);
    for (const auto& entry : root_) {
      const std::string key = entry.first.as<std::string>();
      if (!known_.count(key)) fail(key, "unknown key");
    }
    const std::string problem = m.validate();
    if (!problem.empty()) throw std::runtime_error("platform '" + source_ + "': " + problem);
    return m;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::runtime_error("platform '" + source_ + "': key '" + key + "': " + why);
  }

  void num(const YAML::Node& map, const std::string& key, double& out, const std::string& prefix = "") {
    if (prefix.empty()) known_.insert(key);
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) return;
    try {
      out = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(prefix + key, "expected a number");
    }
    if (!std::isfinite(out)) fail(prefix + key, "must be finite");
  }
  void num(const YAML::Node& map, const std::string& key, int& out, const std::string& prefix = "") {
    double v = out;
    num(map, key, v, prefix);
    out = static_cast<int>(v);
  }

  Eigen::Vector3d vec3(const YAML::Node& map, const std::string& key, const std::string& prefix,
                       const Eigen::Vector3d& fallback) {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) return fallback;
    if (!node.IsSequence() || node.size() != 3) fail(prefix + key, "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = node[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(prefix + key, "expected a list of 3 numbers");
      }
      if (!std::isfinite(v[i])) fail(prefix + key, "must be finite");
    }
    return v;
  }

  void readCameras(PlatformModel& m) {
    known_.insert("cameras");
    const YAML::Node list = root_["cameras"];
    if (!list.IsDefined()) return;
    if (!list.IsSequence()) fail("cameras", "expected a list of camera names");
    for (const auto& item : list) {
      CameraMount cam;
      cam.name = item.as<std::string>();
      known_.insert(cam.name);
      const YAML::Node node = root_[cam.name];
      const std::string prefix = cam.name + ".";
      if (!node.IsMap()) fail(cam.name, "camera listed in 'cameras' needs a map with xyz and rpy");
      cam.T_base_link = poseFromXyzRpy(vec3(node, "xyz", prefix, {0.3, 0.0, 1.0}), vec3(node, "rpy", prefix, {0, 0, 0}));
      CameraIntrinsics& K = cam.intrinsics;
      num(node, "width", K.width, prefix);
      num(node, "height", K.height, prefix);
      num(node, "fx", K.fx, prefix);
      num(node, "fy", K.fy, prefix);
      num(node, "cx", K.cx, prefix);
      num(node, "cy", K.cy, prefix);
      if (K.width < 8 || K.width > 4096 || K.height < 8 || K.height > 4096) fail(prefix + "width", "image size must be in [8, 4096]");
      if (!(K.fx > 0 && K.fy > 0)) fail(prefix + "fx", "focal lengths must be > 0");
      KinectNoiseParams& n = cam.noise;
      num(node, "min_range", n.min_range, prefix);
      num(node, "max_range", n.max_range, prefix);
      num(node, "axial_sigma_coeff", n.axial_sigma_coeff, prefix);
      num(node, "random_dropout", n.random_dropout, prefix);
      if (!(n.min_range > 0 && n.max_range > n.min_range)) fail(prefix + "max_range", "need 0 < min_range < max_range");
      if (!(n.axial_sigma_coeff >= 0)) fail(prefix + "axial_sigma_coeff", "must be >= 0");
      if (!(n.random_dropout >= 0 && n.random_dropout < 1)) fail(prefix + "random_dropout", "must be in [0, 1)");
      m.cameras.push_back(cam);
    }
  }

  YAML::Node root_;
  std::string source_;
  std::set<std::string> known_;
};

}  // namespace

PlatformModel parsePlatformYaml(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("platform '" + source + "': not valid YAML: " + e.what());
  }
  return PlatformYamlReader(root, source).read();
}

PlatformModel loadPlatformYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("platform '" + path + "': cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return parsePlatformYaml(text.str(), path);
}

}  // namespace wheelchair_nav
