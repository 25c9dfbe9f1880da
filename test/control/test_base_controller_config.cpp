// The base controller's parameters: config/base_controller.yaml holds the struct's defaults
// (readBaseControllerConfig through YamlParamReader, as the nodelet reads its ROS parameters),
// the limits are the chair profile's, and bad values fail naming the parameter.
#include <gtest/gtest.h>

#include <fstream>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/control/base_controller_config_reader.hpp"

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

TEST(BaseControllerConfig, ShippedYamlHoldsTheDefaults) {
  const BaseControllerNodeConfig shipped = readFiles({kPackage + "/config/base_controller.yaml"});
  const BaseControllerNodeConfig defaults = readFiles({});
  const RotateTranslateConfig &a = shipped.control, &b = defaults.control;
  EXPECT_EQ(a.max_linear_velocity, b.max_linear_velocity);
  EXPECT_EQ(a.max_angular_velocity, b.max_angular_velocity);
  EXPECT_EQ(a.max_linear_acceleration, b.max_linear_acceleration);
  EXPECT_EQ(a.max_angular_acceleration, b.max_angular_acceleration);
  EXPECT_EQ(a.min_linear_velocity, b.min_linear_velocity);
  EXPECT_EQ(a.min_angular_velocity, b.min_angular_velocity);
  EXPECT_EQ(a.rotation_gain, b.rotation_gain);
  EXPECT_EQ(a.translation_gain, b.translation_gain);
  EXPECT_EQ(a.heading_correction_gain, b.heading_correction_gain);
  EXPECT_EQ(a.rotate_tolerance, b.rotate_tolerance);
  EXPECT_EQ(a.realign_threshold, b.realign_threshold);
  EXPECT_EQ(a.position_tolerance, b.position_tolerance);
  EXPECT_EQ(a.final_heading_tolerance, b.final_heading_tolerance);
  EXPECT_EQ(shipped.chair_file, defaults.chair_file);
  EXPECT_EQ(shipped.pose_frame, defaults.pose_frame);
  EXPECT_EQ(shipped.base_frame, defaults.base_frame);
  EXPECT_EQ(shipped.control_rate, defaults.control_rate);
  EXPECT_EQ(shipped.transform_timeout, defaults.transform_timeout);
  EXPECT_EQ(shipped.obstacle_points, defaults.obstacle_points);
  EXPECT_EQ(shipped.obstacle_stride, defaults.obstacle_stride);
  const ObstacleStopConfig &o = shipped.obstacle, &p = defaults.obstacle;
  EXPECT_EQ(o.stop_distance, p.stop_distance);
  EXPECT_EQ(o.front_offset, p.front_offset);
  EXPECT_EQ(o.half_width, p.half_width);
  EXPECT_EQ(o.height_min, p.height_min);
  EXPECT_EQ(o.height_max, p.height_max);
  EXPECT_EQ(o.min_points, p.min_points);
  const SafetySupervisorConfig &s = shipped.safety, &t = defaults.safety;
  EXPECT_EQ(s.pose_timeout, t.pose_timeout);
  EXPECT_EQ(s.obstacle_timeout, t.obstacle_timeout);
  EXPECT_EQ(s.clock_timeout, t.clock_timeout);
  EXPECT_EQ(s.stop_distance, t.stop_distance);
  EXPECT_EQ(s.watch_obstacles, t.watch_obstacles);
  EXPECT_TRUE(shipped.ignored_limits.empty());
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
           {"control_rate: 0\n", "control_rate"}}) {
    try {
      readYaml(yaml);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
