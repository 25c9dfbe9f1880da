// The base controller's parameters (readBaseControllerConfig through YamlParamReader, as the
// nodelet reads its ROS parameters): the limits are the chair profile's, and bad values fail
// naming the parameter. That config/base_controller.yaml holds the struct's defaults is
// test_shipped_config_defaults' check, as for the other components.
#include <gtest/gtest.h>

#include <fstream>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/control/base_controller_config_reader.hpp"
#include "validation_expectations.hpp"

namespace wheelchair_nav {
namespace {

const std::string kPackage = WHEELCHAIR_NAV_SOURCE_DIR;

BaseControllerNodeConfig readFiles(const std::vector<std::string>& paths) {
  return readBaseControllerConfig(YamlParamReader(paths), kPackage);
}

BaseControllerNodeConfig readYaml(const std::string& yaml) {
  const std::string path = testing::TempDir() + "/base_controller_params.yaml";
  std::ofstream(path) << yaml;
  return readFiles({path});
}

TEST(BaseControllerConfig, LimitsAreTheChairProfiles) {
  const BaseControllerNodeConfig c = readYaml("max_linear_velocity: 2.0\nmax_angular_velocity: 0.4\n");
  const ChairProfile chair = loadChairProfile(kPackage + "/config/chairs/paper.yaml");
  EXPECT_EQ(c.chair_name, chair.name);
  EXPECT_EQ(c.control.max_linear_velocity, chair.controller.max_linear_velocity);
  EXPECT_EQ(c.control.max_angular_velocity, chair.controller.max_angular_velocity);
  ASSERT_EQ(c.ignored_limits.size(), 2u);
  EXPECT_EQ(c.ignored_limits[0].name, "max_linear_velocity");
  EXPECT_EQ(c.ignored_limits[0].given, 2.0);
}

TEST(BaseControllerConfig, ObstaclePointsTurnTheWatchOn) {
  const BaseControllerNodeConfig c = readYaml("obstacle_points: obstacle_camera/depth/points\nstop_distance: 0.8\n");
  EXPECT_TRUE(c.safety.watch_obstacles);
  EXPECT_EQ(c.safety.stop_distance, 0.8);
}

TEST(BaseControllerConfig, BadValuesNameTheParameter) {
  for (const auto& [yaml, name] : std::vector<std::pair<std::string, std::string>>{
           {"pose_timeout: 0\n", "pose_timeout"},
           {"clock_timeout: -1\n", "clock_timeout"},
           {"transform_timeout: -0.1\n", "transform_timeout"},
           {"obstacle_stride: 0\n", "obstacle_stride"},
           {"pose_frame: base_link\n", "base_frame"},
           {"control_rate: 0\n", "control_rate"},
           {"future_tolerance: -0.1\n", "future_tolerance"},
           {"obstacle_min_valid_fraction: 1.5\n", "obstacle_min_valid_fraction"}})
    test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, yaml, name);
}

// A tf wait blocks the controller's queue (no command while it waits): more than 1 s is absurd
// (issue 22, finding 10).
TEST(BaseControllerConfig, TransformTimeoutIsBounded) {
  test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, "transform_timeout: 5.0\n", "transform_timeout");
  test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, "transform_timeout: 1.5\n", "transform_timeout");
  EXPECT_EQ(readYaml("transform_timeout: 1.0\n").transform_timeout, 1.0);
  EXPECT_EQ(readYaml("transform_timeout: 0.0\n").transform_timeout, 0.0);  // no wait: the latest transform
}

// The obstacle stop must leave room to stop: at the paper chair's 0.3 m/s and 0.3 m/s^2, with
// obstacle_timeout 0.5 s + one control period (0.05 s) to react, 0.165 + 0.15 = 0.315 m.
TEST(BaseControllerConfig, StopDistanceShorterThanTheStoppingDistanceIsFatal) {
  const std::string watched = "obstacle_points: obstacle_camera/depth/points\n";
  EXPECT_NO_THROW(readYaml(watched + "stop_distance: 0.32\n"));
  test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, watched + "stop_distance: 0.3\n",
                                "stop_distance");
  test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, watched + "obstacle_timeout: 2.0\n",
                                "stop_distance");
  EXPECT_NO_THROW(readYaml("stop_distance: 0.3\n"));  // no obstacle stop: nothing to check
}

TEST(BaseControllerConfig, ALateTickCountsAsTwoControlPeriods) {
  EXPECT_DOUBLE_EQ(readYaml("control_rate: 10\n").control.max_time_step, 0.2);
  EXPECT_DOUBLE_EQ(readYaml("{}\n").control.max_time_step, 0.1);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
