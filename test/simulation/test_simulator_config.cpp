// The simulator's parameters read by readSimulatorConfig (here through YamlParamReader): the
// defaults are launch/sim.launch's (the simulator has no YAML of its own) and every bad value
// fails naming its parameter.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>

#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/simulation/simulator_config_reader.hpp"
#include "validation_expectations.hpp"

namespace wheelchair_nav {
namespace {

const std::string kPackage = WHEELCHAIR_NAV_SOURCE_DIR;

SimulatorConfig readYaml(const std::string& yaml) {
  const std::string path = testing::TempDir() + "/simulator_params.yaml";
  std::ofstream(path) << yaml;
  return readSimulatorConfig(YamlParamReader(path), kPackage);
}

void expectFailureNaming(const std::string& yaml, const std::string& parameter) {
  test::expectReadRefusesNaming([](const std::string& y) { readYaml(y); }, yaml, parameter);
}

TEST(SimulatorConfig, DefaultsAreTheLaunchFilesDefaults) {
  const SimulatorConfig c = readSimulatorConfig(YamlParamReader(std::vector<std::string>{}), kPackage);
  // launch/sim.launch: world mocap_lab, platform paper, chair paper, seed 1, rate 1, cameras on,
  // 32-bit counters from 0, wheel_encoders, no glitch, no faults, no lockstep (1 s timeout, both clouds).
  EXPECT_EQ(c.world_file, kPackage + "/worlds/mocap_lab.yaml");
  EXPECT_EQ(c.platform_file, kPackage + "/config/platform_paper.yaml");
  EXPECT_EQ(c.chair_file, kPackage + "/config/chairs/paper.yaml");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.real_time_factor, 1.0);
  EXPECT_TRUE(c.cameras_enabled);
  EXPECT_EQ(c.encoder_counter_bits, 32);
  EXPECT_EQ(c.encoder_initial_ticks, 0);
  EXPECT_TRUE(c.publish_wheel_encoders);
  EXPECT_FALSE(c.publish_joint_states);
  EXPECT_TRUE(c.extrinsics_on_tf.empty());
  EXPECT_LT(c.glitch_time, 0.0);
  EXPECT_TRUE(c.faults.empty());
  EXPECT_FALSE(c.lockstep);
  EXPECT_EQ(c.lockstep_timeout, 1.0);
  // The topics lockstep waits for, as sim.launch's arg lists them.
  std::ifstream launch(kPackage + "/launch/sim.launch");
  const std::string text((std::istreambuf_iterator<char>(launch)), std::istreambuf_iterator<char>());
  std::smatch arg;
  ASSERT_TRUE(std::regex_search(text, arg, std::regex(R"(<arg name="lockstep_topics" default="\[([^\]]*)\]")")));
  std::string listed;
  for (const std::string& topic : c.lockstep_topics) listed += (listed.empty() ? "" : ", ") + topic;
  EXPECT_EQ(listed, arg[1].str());
  EXPECT_EQ(c.rates.physics, 600.0);
  EXPECT_EQ(c.rates.camera, 30.0);
  EXPECT_EQ(c.platform.cameras.size(), 2u);  // the paper platform's two Kinects, both in the chair profile
  for (const CameraMount& mount : c.platform.cameras) EXPECT_NE(c.chair.camera(mount.name), nullptr) << mount.name;
}

TEST(SimulatorConfig, ReadsTheGivenValues) {
  const SimulatorConfig c = readYaml(
      "seed: 7\nrate: 0\nencoder_output: both\nencoder_counter_bits: 16\nextrinsics_on_tf: [odom_camera]\n"
      "faults: ['clock_pause:3:2', 'depth_nan:1:0.5']\nlockstep: true\nlockstep_topics: [a/b]\n");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.real_time_factor, 0.0);
  EXPECT_TRUE(c.publish_wheel_encoders && c.publish_joint_states);
  EXPECT_EQ(c.encoder_counter_bits, 16);
  EXPECT_TRUE(c.extrinsicsOnTf("odom_camera"));
  EXPECT_FALSE(c.extrinsicsOnTf("obstacle_camera"));
  ASSERT_EQ(c.faults.faults().size(), 2u);
  EXPECT_EQ(c.faults.faults()[0].type, FaultType::kClockPause);
  EXPECT_EQ(c.lockstep_topics, std::vector<std::string>{"a/b"});
}

TEST(SimulatorConfig, BadValuesNameTheParameter) {
  expectFailureNaming("camera_rate: 700\n", "camera_rate");
  expectFailureNaming("physics_rate: 0\n", "physics_rate");
  expectFailureNaming("rate: -1\n", "rate");
  expectFailureNaming("encoder_counter_bits: 40\n", "encoder_counter_bits");
  expectFailureNaming("encoder_output: counters\n", "encoder_output");
  expectFailureNaming("right_wheel_joint: left_wheel_joint\n", "right_wheel_joint");
  expectFailureNaming("lockstep: true\nlockstep_topics: []\n", "lockstep_topics");
  expectFailureNaming("mocap_frame: base_link\n", "mocap_frame");
  expectFailureNaming("map_frame: mocap\n", "map_frame");
  expectFailureNaming("extrinsics_on_tf: [rear_camera]\n", "extrinsics_on_tf");
  expectFailureNaming("cameras_enabled: false\nextrinsics_on_tf: [odom_camera]\n", "extrinsics_on_tf");
  expectFailureNaming("faults: ['depth_nan:soon:1']\n", "faults");
  expectFailureNaming("world_file: ''\n", "world_file");
}

// Issue 23 (1): the sensors' driver clocks. Default: exact stamps, as sim.launch's args say.
TEST(SimulatorConfig, SensorTimingDefaultsToExactStampsAsTheLaunchFile) {
  const SimulatorConfig c = readSimulatorConfig(YamlParamReader(std::vector<std::string>{}), kPackage);
  EXPECT_TRUE(c.camera_clock.exact());
  EXPECT_TRUE(c.encoder_clock.exact());
  std::ifstream launch(kPackage + "/launch/sim.launch");
  const std::string text((std::istreambuf_iterator<char>(launch)), std::istreambuf_iterator<char>());
  for (const char* arg : {"camera_latency", "camera_jitter", "camera_drop_probability", "camera_late_probability",
                          "encoder_jitter", "clock_offset"})
    EXPECT_TRUE(std::regex_search(text, std::regex(std::string("<arg name=\"") + arg + "\" default=\"0(\\.0)?\"")))
        << arg;
  std::smatch late_delay;
  ASSERT_TRUE(std::regex_search(text, late_delay, std::regex(R"re(<arg name="camera_late_delay" default="([^"]*)")re")));
  EXPECT_EQ(std::stod(late_delay[1].str()), c.camera_clock.late_delay);
}

TEST(SimulatorConfig, ReadsTheSensorTiming) {
  const SimulatorConfig c = readYaml(
      "camera_latency: 0.05\ncamera_jitter: 0.003\ncamera_drop_probability: 0.02\ncamera_late_probability: 0.01\n"
      "camera_late_delay: 0.066\nencoder_jitter: 0.002\nclock_offset: -0.012\n");
  EXPECT_EQ(c.camera_clock.latency, 0.05);
  EXPECT_EQ(c.camera_clock.jitter, 0.003);
  EXPECT_EQ(c.camera_clock.drop_probability, 0.02);
  EXPECT_EQ(c.camera_clock.late_probability, 0.01);
  EXPECT_EQ(c.camera_clock.late_delay, 0.066);
  EXPECT_EQ(c.camera_clock.offset, -0.012);  // the cameras' clock minus the encoders'
  EXPECT_EQ(c.encoder_clock.jitter, 0.002);
  EXPECT_TRUE(c.encoder_clock.latency == 0.0 && c.encoder_clock.offset == 0.0 && c.encoder_clock.drop_probability == 0.0);
}

TEST(SimulatorConfig, AbsurdSensorTimingNamesTheParameter) {
  expectFailureNaming("camera_latency: -0.01\n", "camera_latency");
  expectFailureNaming("camera_latency: 30\n", "camera_latency");  // seconds, not ms
  expectFailureNaming("camera_jitter: .nan\n", "camera_jitter");
  expectFailureNaming("camera_drop_probability: 1\n", "camera_drop_probability");
  expectFailureNaming("camera_late_probability: -0.5\n", "camera_late_probability");
  expectFailureNaming("camera_late_delay: 3\n", "camera_late_delay");
  expectFailureNaming("encoder_jitter: 0.5\n", "encoder_jitter");
  expectFailureNaming("clock_offset: 100\n", "clock_offset");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
