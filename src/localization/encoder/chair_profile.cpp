#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/yaml_map_reader.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {

namespace {

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

class ChairProfileReader : YamlMapReader {
 public:
  ChairProfileReader(const YAML::Node& root, const std::string& source) : YamlMapReader(root, "chair profile", source) {}

  ChairProfile read() {
    ChairProfile c;
    c.name = str("name");
    readRequiredNumbers(root(), "", {{"wheel_radius", &c.wheel_radius_m}, {"wheelbase", &c.wheelbase_m}});
    c.ticks_per_revolution = whole("ticks_per_revolution");
    c.counter_bits = whole("counter_bits");
    readCameras(c);
    readController(c);
    readCalibration(c);
    rejectUnknownTopLevelKeys();
    const std::string problem = c.validate();
    if (!problem.empty()) {
      const size_t colon = problem.find(':');
      fail(problem.substr(0, colon), colon == std::string::npos ? problem : problem.substr(colon + 2));
    }
    return c;
  }

 private:
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& prefix) {
    const YAML::Node node = entry(map, key, prefix);
    if (!present(node)) fail(prefix + key, "missing");
    return node;
  }
  int whole(const std::string& key) {
    const double v = number(required(root(), key, ""), key);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(key, "must be a whole number");
    return static_cast<int>(v);
  }
  std::string str(const std::string& key) {
    const YAML::Node node = required(root(), key, "");
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }

  void readCameras(ChairProfile& c) {
    const YAML::Node list = required(root(), "cameras", "");
    if (!list.IsSequence()) fail("cameras", "expected a list of camera names");
    for (const auto& item : list) {
      if (!item.IsScalar() || item.as<std::string>().empty()) fail("cameras", "expected a list of camera names");
      CameraMount cam;
      cam.name = item.as<std::string>();
      if (c.camera(cam.name)) fail("cameras", "'" + cam.name + "' is listed twice");
      const YAML::Node node = entry(root(), cam.name, "");
      if (!present(node)) fail(cam.name, "missing (listed in 'cameras')");
      if (!node.IsMap()) fail(cam.name, "expected a map with xyz and rpy");
      const std::string prefix = cam.name + ".";
      cam.T_base_link = poseFromXyzRpy(vector3(required(node, "xyz", prefix), prefix + "xyz", "expected a number"),
                                       vector3(required(node, "rpy", prefix), prefix + "rpy", "expected a number"));
      rejectUnknownKeys(node, prefix, {"xyz", "rpy"});
      c.cameras.push_back(cam);
    }
  }

  void readController(ChairProfile& c) {
    const YAML::Node node = required(root(), "controller", "");
    if (!node.IsMap()) fail("controller", "expected a map of the controller's limits");
    ChairControllerLimits& l = c.controller;
    const std::vector<YamlNumber> limits = {{"max_linear_velocity", &l.max_linear_velocity},
                                            {"max_angular_velocity", &l.max_angular_velocity},
                                            {"max_linear_acceleration", &l.max_linear_acceleration},
                                            {"max_angular_acceleration", &l.max_angular_acceleration}};
    readRequiredNumbers(node, "controller.", limits);
    rejectUnknownKeys(node, "controller.", keysOf(limits));
  }

  void readCalibration(ChairProfile& c) {
    const YAML::Node node = entry(root(), "calibration", "");
    if (!present(node)) return;  // nominal
    if (!node.IsMap()) fail("calibration", "expected a map");
    const std::string prefix = "calibration.";
    EncoderCalibration& k = c.calibration;
    const std::vector<YamlNumber> factors = {{"wheelbase_scale", &k.wheelbase_scale},
                                             {"left_radius_scale", &k.left_radius_scale},
                                             {"right_radius_scale", &k.right_radius_scale}};
    const std::vector<YamlNumber> uncertainties = {{"wheelbase_scale_sigma", &k.wheelbase_scale_sigma},
                                                   {"radius_ratio_sigma", &k.radius_ratio_sigma},
                                                   {"distance_scale_sigma", &k.distance_scale_sigma},
                                                   {"turn_onset_yaw", &k.turn_onset_yaw_rad},
                                                   {"turn_onset_yaw_sigma", &k.turn_onset_yaw_sigma}};
    readRequiredNumbers(node, prefix, factors);
    readOptionalNumbers(node, prefix, uncertainties);
    const YAML::Node meta = node["metadata"];
    if (present(meta)) {
      if (!meta.IsMap()) fail(prefix + "metadata", "expected a map of strings");
      for (const auto& item : meta) {
        const std::string key = item.first.as<std::string>();
        if (!item.second.IsScalar()) fail(prefix + "metadata." + key, "expected a string");
        c.calibration_metadata[key] = item.second.as<std::string>();
      }
    }
    std::set<std::string> allowed = keysOf(factors);
    allowed.merge(keysOf(uncertainties));
    allowed.insert("metadata");
    rejectUnknownKeys(node, prefix, allowed);
    c.has_calibration = true;
  }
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
  return ChairProfileReader(parseYaml(yaml_text, "chair profile '" + source + "': not valid YAML: "), source).read();
}

ChairProfile loadChairProfile(const std::string& path) { return parseChairProfile(readChairProfileText(path), path); }

}  // namespace wheelchair_nav
