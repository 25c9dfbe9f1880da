#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/yaml_map_reader.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"

namespace wheelchair_nav {
namespace {

class PlatformYamlReader : YamlMapReader {
 public:
  PlatformYamlReader(const YAML::Node& root, const std::string& source) : YamlMapReader(root, "platform", source) {}

  /// Every key is optional: one left out keeps PlatformModel's default.
  PlatformModel read() {
    PlatformModel m;
    double tpr = m.ticks_per_revolution;
    readOptionalNumbers(root(), "",
                        {{"wheel_radius", &m.wheel_radius_m}, {"wheelbase", &m.wheelbase_m}, {"ticks_per_revolution", &tpr}});
    if (tpr != std::floor(tpr)) fail("ticks_per_revolution", "must be a whole number");
    m.ticks_per_revolution = static_cast<int>(tpr);
    DriveLimits& l = m.limits;
    readOptionalNumbers(root(), "",
                        {{"left_radius_scale", &m.left_radius_scale},
                         {"right_radius_scale", &m.right_radius_scale},
                         {"wheelbase_scale", &m.wheelbase_scale},
                         {"caster_turn_bias_deg", &m.caster_turn_bias_deg},
                         {"caster_turn_sigma_deg", &m.caster_turn_sigma_deg},
                         {"caster_settle_time", &m.caster_settle_time},
                         {"slip_variance_per_m", &m.slip_variance_per_m},
                         {"max_linear_velocity", &l.max_linear_velocity},
                         {"max_angular_velocity", &l.max_angular_velocity},
                         {"max_linear_acceleration", &l.max_linear_acceleration},
                         {"max_angular_acceleration", &l.max_angular_acceleration},
                         {"lag_time_constant", &l.lag_time_constant},
                         {"deadband_linear", &l.deadband_linear},
                         {"deadband_angular", &l.deadband_angular},
                         {"command_timeout", &l.command_timeout}});
    readCameras(m);
    rejectUnknownTopLevelKeys();
    const std::string problem = m.validate();
    if (!problem.empty()) throw std::runtime_error(errorPrefix() + problem);
    return m;
  }

 private:
  Eigen::Vector3d vector3Or(const YAML::Node& map, const std::string& key, const std::string& prefix,
                            const Eigen::Vector3d& fallback) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) return fallback;
    return vector3(node, prefix + key, "expected a list of 3 numbers");
  }

  void readCameras(PlatformModel& m) {
    const YAML::Node list = entry(root(), "cameras", "");
    if (!list.IsDefined()) return;
    if (!list.IsSequence()) fail("cameras", "expected a list of camera names");
    for (const auto& item : list) {
      CameraMount cam;
      cam.name = item.as<std::string>();
      const YAML::Node node = entry(root(), cam.name, "");
      const std::string prefix = cam.name + ".";
      if (!node.IsDefined() || !node.IsMap()) fail(cam.name, "camera listed in 'cameras' needs a map with xyz and rpy");
      cam.T_base_link = poseFromXyzRpy(vector3Or(node, "xyz", prefix, {0.3, 0.0, 1.0}), vector3Or(node, "rpy", prefix, {0, 0, 0}));
      CameraIntrinsics& K = cam.intrinsics;
      double width = K.width, height = K.height;  // read as numbers, truncated to whole pixels
      readOptionalNumbers(node, prefix,
                          {{"width", &width}, {"height", &height}, {"fx", &K.fx}, {"fy", &K.fy}, {"cx", &K.cx}, {"cy", &K.cy}});
      K.width = static_cast<int>(width);
      K.height = static_cast<int>(height);
      if (K.width < 8 || K.width > 4096 || K.height < 8 || K.height > 4096) fail(prefix + "width", "image size must be in [8, 4096]");
      if (!(K.fx > 0 && K.fy > 0)) fail(prefix + "fx", "focal lengths must be > 0");
      KinectNoiseParams& n = cam.noise;
      readOptionalNumbers(node, prefix,
                          {{"min_range", &n.min_range},
                           {"max_range", &n.max_range},
                           {"axial_sigma_coeff", &n.axial_sigma_coeff},
                           {"random_dropout", &n.random_dropout}});
      if (!(n.min_range > 0 && n.max_range > n.min_range)) fail(prefix + "max_range", "need 0 < min_range < max_range");
      if (!(n.axial_sigma_coeff >= 0)) fail(prefix + "axial_sigma_coeff", "must be >= 0");
      if (!(n.random_dropout >= 0 && n.random_dropout < 1)) fail(prefix + "random_dropout", "must be in [0, 1)");
      m.cameras.push_back(cam);
    }
  }
};

}  // namespace

PlatformModel parsePlatformYaml(const std::string& yaml_text, const std::string& source) {
  return PlatformYamlReader(parseYaml(yaml_text, "platform '" + source + "': not valid YAML: "), source).read();
}

PlatformModel loadPlatformYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("platform '" + path + "': cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return parsePlatformYaml(text.str(), path);
}

}  // namespace wheelchair_nav
