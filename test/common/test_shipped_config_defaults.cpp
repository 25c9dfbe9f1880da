// One source for every setting: each component's shipped config/<component>.yaml says what its
// default-constructed config struct says, key by key, and holds no key its reader ignores.
// The check reads the YAML through the component's own readXConfig() with a reader that,
// for every key, compares the file's value with the fallback the reader passes, which is the
// default-constructed struct's value.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/control/base_controller_config_reader.hpp"
#include "wheelchair_nav/control/drive_watchdog_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper_config_reader.hpp"
#include "wheelchair_nav/planning/path_planner_config_reader.hpp"

namespace wheelchair_nav {
namespace {

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

template <typename T>
std::string show(const T& v) {
  std::ostringstream s;
  if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    for (const std::string& e : v) s << e << ",";
  } else {
    s.precision(17);
    s << v;
  }
  return s.str();
}

/// A parameter reader over one shipped YAML file (plus the values a launch file sets, which
/// are not compared) that notes every key whose value differs from the reader's fallback.
class DefaultsChecker : public ParamChecks<DefaultsChecker> {
 public:
  DefaultsChecker(const std::string& file, const std::string& launch_yaml)
      : file_(file), shipped_(file), launch_(YAML::Load(launch_yaml)) {}

  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    read_.insert(name);
    if (const YAML::Node given = launch_[name]) return given.as<T>();
    const T value = shipped_.get(name, fallback);
    if (!(value == fallback)) differences_.push_back(name + ": " + show(value) + " in the YAML, " + show(fallback) + " in the struct");
    return value;
  }
  bool has(const std::string& name) const { return launch_[name] || shipped_.has(name); }
  [[noreturn]] void fail(const std::string& name, const std::string& why) const { shipped_.fail(name, why); }
  void require(const std::string& problem) const { shipped_.require(problem); }

  const std::vector<std::string>& differences() const { return differences_; }
  /// The file's keys no get() asked for.
  std::vector<std::string> unread() const {
    std::vector<std::string> out;
    for (const auto& entry : YAML::LoadFile(file_)) {
      const std::string key = entry.first.as<std::string>();
      if (!read_.count(key)) out.push_back(key);
    }
    return out;
  }

 private:
  std::string file_;
  YamlParamReader shipped_;
  YAML::Node launch_;
  mutable std::set<std::string> read_;
  mutable std::vector<std::string> differences_;
};

struct Component {
  const char* file;
  std::string launch_yaml;  ///< what its launch file sets beside the YAML
  std::function<void(const DefaultsChecker&)> read;
};

class ShippedConfig : public ::testing::TestWithParam<Component> {};

TEST_P(ShippedConfig, EqualsTheStructDefaultsAndHasNoUnreadKey) {
  const Component& c = GetParam();
  const DefaultsChecker checker(configPath(c.file), c.launch_yaml);
  ASSERT_NO_THROW(c.read(checker));
  for (const std::string& d : checker.differences()) ADD_FAILURE() << c.file << ": " << d;
  for (const std::string& key : checker.unread()) ADD_FAILURE() << c.file << ": key '" << key << "' is read by no one";
}

const std::string kChair = configPath("chairs/paper.yaml");

INSTANTIATE_TEST_SUITE_P(
    Components, ShippedConfig,
    ::testing::Values(
        Component{"icp_odometry.yaml", "{}", [](const DefaultsChecker& p) { readIcpOdometryNodeConfig(p); }},
        // ekf_correction.launch sets the chair profile and the covariance file.
        Component{"ekf_correction.yaml",
                  "{chair_file: '" + kChair + "', calibration_file: '" + configPath("covariances_calibrated.yaml") + "'}",
                  [](const DefaultsChecker& p) { readEkfCorrectionNodeConfig(p); }},
        Component{"encoder_odometry.yaml", "{}",
                  [](const DefaultsChecker& p) { readEncoderOdometryNodeConfig(p, kChair); }},
        Component{"obstacle_mapper.yaml", "{}", [](const DefaultsChecker& p) { readObstacleMapperNodeConfig(p); }},
        Component{"path_planner.yaml", "{}", [](const DefaultsChecker& p) { readPathPlannerNodeConfig(p); }},
        Component{"drive_watchdog.yaml", "{chair_file: '" + kChair + "'}",
                  [](const DefaultsChecker& p) { readDriveWatchdogConfig(p, WHEELCHAIR_NAV_SOURCE_DIR); }},
        // The limits' fallbacks are the chair profile's: a limit the YAML sets differently is a difference.
        Component{"base_controller.yaml", "{}",
                  [](const DefaultsChecker& p) { readBaseControllerConfig(p, WHEELCHAIR_NAV_SOURCE_DIR); }}),
    [](const ::testing::TestParamInfo<Component>& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

// The launched ICP runs icp_odometry.yaml then icp_calibrated.yaml: the calibrated file
// overrides only what was measured, no tuning knob, so the base file is what runs.
TEST(ShippedConfig, IcpCalibratedOverridesNoTuningKnob) {
  const YAML::Node calibrated = YAML::LoadFile(configPath("icp_calibrated.yaml"));
  ASSERT_TRUE(calibrated.IsMap());
  const IcpConfig base = readIcpConfig(YamlParamReader(configPath("icp_odometry.yaml")));
  const IcpConfig launched =
      readIcpConfig(YamlParamReader(std::vector<std::string>{configPath("icp_odometry.yaml"), configPath("icp_calibrated.yaml")}));
  for (const auto& entry : calibrated) ADD_FAILURE() << "icp_calibrated.yaml sets '" << entry.first.as<std::string>() << "'";
  EXPECT_EQ(launched.max_correspondence_distance_m, base.max_correspondence_distance_m);
  EXPECT_EQ(launched.target, base.target);
}

// The nominal geometry has one source, the chair profile: the struct defaults are the paper
// chair's, and its wheelbase is inside the one validity range.
TEST(ShippedConfig, NominalGeometryDefaultsAreThePaperChairs) {
  const ChairProfile paper = loadChairProfile(kChair);
  EXPECT_EQ(ChairProfile{}.wheelbase_m, paper.wheelbase_m);
  EXPECT_EQ(ChairProfile{}.wheel_radius_m, paper.wheel_radius_m);
  EXPECT_EQ(EncoderOdometryConfig{}.wheelbase_m, paper.wheelbase_m);
  EXPECT_EQ(EncoderOdometryConfig{}.wheel_radius_m, paper.wheel_radius_m);
  EXPECT_EQ(EncoderSelfCalibrationConfig{}.nominal_wheelbase_m, paper.wheelbase_m);
  EXPECT_TRUE(plausibleWheelbase(paper.wheelbase_m));
  EXPECT_FALSE(plausibleWheelbase(kMinWheelbaseM - 0.01));
  EXPECT_FALSE(plausibleWheelbase(kMaxWheelbaseM + 0.01));
  // The encoder odometry and the profile refuse the same wheelbases.
  EncoderOdometryConfig odometry;
  odometry.wheelbase_m = kMaxWheelbaseM + 0.01;
  EXPECT_NE(odometry.validate().find("wheelbase"), std::string::npos);
  ChairProfile chair = paper;
  chair.wheelbase_m = kMaxWheelbaseM + 0.01;
  EXPECT_NE(chair.validate().find("wheelbase"), std::string::npos);
}

// The chair facts are the profile's alone: the encoder odometry's parameters refuse them.
TEST(ShippedConfig, EncoderOdometryRefusesChairFacts) {
  const DefaultsChecker with_wheelbase(configPath("encoder_odometry.yaml"), "{wheelbase: 0.6}");
  EXPECT_THROW(readEncoderOdometryNodeConfig(with_wheelbase, kChair), std::invalid_argument);
}

// An integer outside its range fails naming the parameter.
TEST(ShippedConfig, IntegerRangesNameTheParameter) {
  const DefaultsChecker bad_queue(configPath("icp_odometry.yaml"), "{cloud_queue_size: 0}");
  try {
    readIcpOdometryNodeConfig(bad_queue);
    ADD_FAILURE() << "cloud_queue_size 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cloud_queue_size"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[1, 10000]"), std::string::npos) << e.what();
  }
  const DefaultsChecker bad_cells(configPath("path_planner.yaml"), "{max_grid_cells: 0}");
  EXPECT_THROW(readPathPlannerNodeConfig(bad_cells), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
