#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {

namespace {

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

class ChairProfileReader {
 public:
  ChairProfileReader(const YAML::Node& root, std::string source) : root_(root), source_(std::move(source)) {}

  ChairProfile read() {
    if (!root_.IsMap()) fail("", "the file must be a YAML map");
    ChairProfile c;
    c.name = str(root_, "name");
    c.wheel_radius_m = num(root_, "wheel_radius");
    c.wheelbase_m = num(root_, "wheelbase");
    c.ticks_per_revolution = whole(root_, "ticks_per_revolution");
    c.counter_bits = whole(root_, "counter_bits");
    readCameras(c);
    readController(c);
    readCalibration(c);
    for (const auto& entry : root_) {
      const std::string key = entry.first.as<std::string>();
      if (!known_.count(key)) fail(key, "unknown key");
    }
    const std::string problem = c.validate();
    if (!problem.empty()) {
      const size_t colon = problem.find(':');
      fail(problem.substr(0, colon), colon == std::string::npos ? problem : problem.substr(colon + 2));
    }
    return c;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::runtime_error("chair profile '" + source_ + "': key '" + key + "': " + why);
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& prefix) {
    if (prefix.empty()) known_.insert(key);
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) fail(prefix + key, "missing");
    return node;
  }
  double num(const YAML::Node& map, const std::string& key, const std::string& prefix = "") {
    return toNumber(required(map, key, prefix), prefix + key);
  }
  double toNumber(const YAML::Node& node, const std::string& full_key) const {
    double v = 0.0;
    if (!node.IsScalar()) fail(full_key, "expected a number");
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(full_key, "expected a number");
    }
    if (!std::isfinite(v)) fail(full_key, "must be finite");
    return v;
  }
  int whole(const YAML::Node& map, const std::string& key) {
    const double v = num(map, key);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(key, "must be a whole number");
    return static_cast<int>(v);
  }
  std::string str(const YAML::Node& map, const std::string& key) {
    const YAML::Node node = required(map, key, "");
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }
  Eigen::Vector3d vec3(const YAML::Node& map, const std::string& key, const std::string& prefix) {
    const YAML::Node node = required(map, key, prefix);
    if (!node.IsSequence() || node.size() != 3) fail(prefix + key, "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = toNumber(node[i], prefix + key);
    return v;
  }
  void noOtherKeys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& allowed) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!allowed.count(key)) fail(prefix + key, "unknown key");
    }
  }

  void readCameras(ChairProfile& c) {
    const YAML::Node list = required(root_, "cameras", "");
    if (!list.IsSequence()) fail("cameras", "expected a list of camera names");
    for (const auto& item : list) {
      if (!item.IsScalar() || item.as<std::string>().empty()) fail("cameras", "expected a list of camera names");
      CameraMount cam;
      cam.name = item.as<std::string>();
      if (c.camera(cam.name)) fail("cameras", "'" + cam.name + "' is listed twice");
      known_.insert(cam.name);
      const YAML::Node node = root_[cam.name];
      if (!node.IsDefined() || node.IsNull()) fail(cam.name, "missing (listed in 'cameras')");
      if (!node.IsMap()) fail(cam.name, "expected a map with xyz and rpy");
      const std::string prefix = cam.name + ".";
      cam.T_base_link = poseFromXyzRpy(vec3(node, "xyz", prefix), vec3(node, "rpy", prefix));
      noOtherKeys(node, prefix, {"xyz", "rpy"});
      c.cameras.push_back(cam);
    }
  }

  void readController(ChairProfile& c) {
    const YAML::Node node = required(root_, "controller", "");
    if (!node.IsMap()) fail("controller", "expected a map of the controller's limits");
    const std::string prefix = "controller.";
    ChairControllerLimits& l = c.controller;
    l.max_linear_velocity = num(node, "max_linear_velocity", prefix);
    l.max_angular_velocity = num(node, "max_angular_velocity", prefix);
    l.max_linear_acceleration = num(node, "max_linear_acceleration", prefix);
    l.max_angular_acceleration = num(node, "max_angular_acceleration", prefix);
    noOtherKeys(node, prefix,
                {"max_linear_velocity", "max_angular_velocity", "max_linear_acceleration", "max_angular_acceleration"});
  }

  void readCalibration(ChairProfile& c) {
    known_.insert("calibration");
    const YAML::Node node = root_["calibration"];
    if (!node.IsDefined() || node.IsNull()) return;  // nominal
    if (!node.IsMap()) fail("calibration", "expected a map");
    const std::string prefix = "calibration.";
    EncoderCalibration& k = c.calibration;
    k.wheelbase_scale = num(node, "wheelbase_scale", prefix);
    k.left_radius_scale = num(node, "left_radius_scale", prefix);
    k.right_radius_scale = num(node, "right_radius_scale", prefix);
    const auto optional = [&](const char* key, double& out) {
      const YAML::Node v = node[key];
      if (v.IsDefined() && !v.IsNull()) out = toNumber(v, prefix + key);
    };
    optional("wheelbase_scale_sigma", k.wheelbase_scale_sigma);
    optional("radius_ratio_sigma", k.radius_ratio_sigma);
    optional("distance_scale_sigma", k.distance_scale_sigma);
    optional("turn_onset_yaw", k.turn_onset_yaw_rad);
    optional("turn_onset_yaw_sigma", k.turn_onset_yaw_sigma);
    const YAML::Node meta = node["metadata"];
    if (meta.IsDefined() && !meta.IsNull()) {
      if (!meta.IsMap()) fail(prefix + "metadata", "expected a map of strings");
      for (const auto& entry : meta) {
        const std::string key = entry.first.as<std::string>();
        if (!entry.second.IsScalar()) fail(prefix + "metadata." + key, "expected a string");
        c.calibration_metadata[key] = entry.second.as<std::string>();
      }
    }
    noOtherKeys(node, prefix,
                {"wheelbase_scale", "left_radius_scale", "right_radius_scale", "wheelbase_scale_sigma",
                 "radius_ratio_sigma", "distance_scale_sigma", "turn_onset_yaw", "turn_onset_yaw_sigma", "metadata"});
    c.has_calibration = true;
  }

  YAML::Node root_;
  std::string source_;
  std::set<std::string> known_;
};

}  // namespace

std::string readChairProfileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("chair profile '" + path + "': cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("chair profile '" + path + "': cannot read the file");
  return text.str();
}

const CameraMount* ChairProfile::camera(const std::string& camera_name) const {
  for (const CameraMount& m : cameras)
    if (m.name == camera_name) return &m;
  return nullptr;
}

std::string ChairProfile::calibrationSummary() const {
  if (!has_calibration) return "none (nominal geometry)";
  std::ostringstream s;
  s << "wheelbase_scale " << calibration.wheelbase_scale << ", left_radius_scale " << calibration.left_radius_scale
    << ", right_radius_scale " << calibration.right_radius_scale << " (effective radii " << leftWheelRadius() << " / "
    << rightWheelRadius() << " m, wheelbase " << effectiveWheelbase() << " m)";
  if (!calibration_metadata.empty()) {
    s << ";";
    for (const auto& [key, value] : calibration_metadata) s << " " << key << ": " << value;
  }
  return s.str();
}

std::string ChairProfile::validate() const {
  std::ostringstream why;
  const auto check = [&why](bool ok, const std::string& key, double value, const char* range) {
    if (!ok && why.tellp() == 0) why << key << ": must be " << range << ", got " << value;
  };
  if (name.empty()) return "name: must not be empty";
  check(inRange(wheel_radius_m, 0.02, 1.0), "wheel_radius", wheel_radius_m, "in [0.02, 1] m");
  check(plausibleWheelbase(wheelbase_m), "wheelbase", wheelbase_m, "in [0.1, 3] m");
  check(ticks_per_revolution >= 0 && ticks_per_revolution <= (1 << 24), "ticks_per_revolution", ticks_per_revolution,
        "in [0, 2^24] (0: from each message)");
  check(counter_bits >= 8 && counter_bits <= 32, "counter_bits", counter_bits, "in [8, 32]");
  // The ranges of cfg/BaseController.cfg: dynamic_reconfigure would clamp a value outside.
  check(inRange(controller.max_linear_velocity, 1e-3, 2.0), "controller.max_linear_velocity",
        controller.max_linear_velocity, "in (0, 2] m/s");
  check(inRange(controller.max_angular_velocity, 1e-3, 3.0), "controller.max_angular_velocity",
        controller.max_angular_velocity, "in (0, 3] rad/s");
  check(inRange(controller.max_linear_acceleration, 0.01, 3.0), "controller.max_linear_acceleration",
        controller.max_linear_acceleration, "in [0.01, 3] m/s^2");
  check(inRange(controller.max_angular_acceleration, 0.01, 6.0), "controller.max_angular_acceleration",
        controller.max_angular_acceleration, "in [0.01, 6] rad/s^2");
  if (why.tellp() != 0) return why.str();
  std::set<std::string> names;
  for (const CameraMount& m : cameras) {
    if (m.name.empty()) return "cameras: a camera name is empty";
    if (!names.insert(m.name).second) return "cameras: '" + m.name + "' is listed twice";
    const Eigen::Vector3d t = m.T_base_link.translation();
    if (!t.allFinite() || t.norm() > 5.0) return m.name + ".xyz: must be finite and within 5 m of base_link";
    if (!m.T_base_link.linear().allFinite()) return m.name + ".rpy: must be finite";
  }
  if (has_calibration) {
    const std::string problem = calibration.validate();
    if (!problem.empty()) return "calibration." + problem;
  }
  return "";
}

ChairProfile parseChairProfile(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("chair profile '" + source + "': not valid YAML: " + e.what());
  }
  return ChairProfileReader(root, source).read();
}

ChairProfile loadChairProfile(const std::string& path) { return parseChairProfile(readChairProfileText(path), path); }

}  // namespace wheelchair_nav
