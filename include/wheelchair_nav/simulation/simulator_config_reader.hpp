#pragma once
// The simulator's parameter names, for the nodelet (ROS parameters) and anything reading the
// same keys from YAML.
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/simulation/simulator_config.hpp"

namespace wheelchair_nav {

/// The drivers' clocks (SimulatorConfig::camera_clock, encoder_clock): each parameter into its
/// field; a value SensorClockParams::validate() refuses fails naming the parameter.
template <typename Params>
void readSensorClocks(const Params& p, SimulatorConfig& c) {
  struct Entry {
    const char* param;
    const char* field;  // as validate() names it
    SensorClockParams* clock;
    double SensorClockParams::*member;
  };
  const Entry entries[] = {
      {"camera_latency", "latency", &c.camera_clock, &SensorClockParams::latency},
      {"camera_jitter", "jitter", &c.camera_clock, &SensorClockParams::jitter},
      {"camera_drop_probability", "drop_probability", &c.camera_clock, &SensorClockParams::drop_probability},
      {"camera_late_probability", "late_probability", &c.camera_clock, &SensorClockParams::late_probability},
      {"camera_late_delay", "late_delay", &c.camera_clock, &SensorClockParams::late_delay},
      {"clock_offset", "offset", &c.camera_clock, &SensorClockParams::offset},  // the cameras' clock ahead
      {"encoder_jitter", "jitter", &c.encoder_clock, &SensorClockParams::jitter}};
  for (const Entry& e : entries) {
    double& value = e.clock->*e.member;
    value = p.get(e.param, value);
    const std::string problem = e.clock->validate();  // "field: why"
    if (problem.rfind(std::string(e.field) + ": ", 0) == 0) p.fail(e.param, problem.substr(std::strlen(e.field) + 2));
  }
}

/// `Params` as for readIcpConfig(); `package_dir`: where the default world, platform and chair
/// files are. Loads the platform and chair files (their errors name the file) and checks that
/// they fit together. Fails on the first invalid parameter.
template <typename Params>
SimulatorConfig readSimulatorConfig(const Params& p, const std::string& package_dir) {
  SimulatorConfig c;
  c.world_file = p.nonEmpty("world_file", package_dir + "/worlds/mocap_lab.yaml");
  c.seed = static_cast<uint64_t>(p.get("seed", 1));
  c.real_time_factor = p.nonNegative("rate", c.real_time_factor);
  SimulationRates& r = c.rates;
  r.physics = p.positive("physics_rate", r.physics);
  // A physics step yields at most one sample of each stream.
  for (const auto& [name, rate] : {std::pair<const char*, double*>{"encoder_rate", &r.encoder},
                                   {"ground_truth_rate", &r.ground_truth}, {"camera_rate", &r.camera},
                                   {"clock_rate", &r.clock}}) {
    *rate = p.positive(name, *rate);
    if (*rate > r.physics) p.fail(name, "must not exceed physics_rate");
  }
  c.cameras_enabled = p.get("cameras_enabled", c.cameras_enabled);
  c.encoder_counter_bits = p.get("encoder_counter_bits", c.encoder_counter_bits);
  if (c.encoder_counter_bits < 8 || c.encoder_counter_bits > 32) p.fail("encoder_counter_bits", "must be in [8, 32]");
  c.encoder_initial_ticks = static_cast<int64_t>(p.get("encoder_initial_ticks", 0.0));
  const std::string output = p.template get<std::string>("encoder_output", "wheel_encoders");
  if (output != "wheel_encoders" && output != "joint_states" && output != "both")
    p.fail("encoder_output", "must be wheel_encoders, joint_states or both, got '" + output + "'");
  c.publish_wheel_encoders = output != "joint_states";
  c.publish_joint_states = output != "wheel_encoders";
  p.differentNames("left_wheel_joint", c.left_wheel_joint, "right_wheel_joint", c.right_wheel_joint);
  c.glitch_time = p.get("glitch_time", c.glitch_time);
  c.glitch_ticks = static_cast<int64_t>(p.get("glitch_ticks", 100000.0));
  c.mocap_position_noise = p.nonNegative("mocap_position_noise", c.mocap_position_noise);
  c.mocap_yaw_noise = p.nonNegative("mocap_yaw_noise", c.mocap_yaw_noise);
  c.lockstep = p.get("lockstep", c.lockstep);
  c.lockstep_topics = p.get("lockstep_topics", c.lockstep_topics);
  c.lockstep_timeout = p.positive("lockstep_timeout", c.lockstep_timeout);
  if (c.lockstep && c.lockstep_topics.empty()) p.fail("lockstep_topics", "must name at least one topic when lockstep is on");
  p.uniqueFrames({{"base_frame", c.base_frame}, {"mocap_frame", c.mocap_frame}, {"mocap_body_frame", c.mocap_body_frame}});
  c.map_frame = p.get("map_frame", c.map_frame);  // empty: not published
  if (c.map_frame == c.base_frame || c.map_frame == c.mocap_frame || c.map_frame == c.mocap_body_frame)
    p.fail("map_frame", "'" + c.map_frame + "' is the same frame as another *_frame parameter");
  c.platform_file = p.nonEmpty("platform_file", package_dir + "/config/platform_paper.yaml");
  c.platform = loadPlatformYaml(c.platform_file);
  c.chair_file = p.nonEmpty("chair_file", package_dir + "/config/chairs/paper.yaml");
  c.chair = loadChairProfile(c.chair_file);
  if (c.cameras_enabled)
    for (const CameraMount& mount : c.platform.cameras)
      if (!c.chair.camera(mount.name))
        p.fail("chair_file", "'" + c.chair_file + "' has no mount for the camera '" + mount.name +
                                 "' the platform renders (platform_file '" + c.platform_file + "')");
  c.extrinsics_on_tf = p.template get<std::vector<std::string>>("extrinsics_on_tf", {});
  for (const std::string& name : c.extrinsics_on_tf) {
    bool rendered = false;
    for (const CameraMount& mount : c.platform.cameras) rendered = rendered || mount.name == name;
    if (!rendered || !c.cameras_enabled)
      p.fail("extrinsics_on_tf", "'" + name + "' is not a camera the simulator renders (cameras_enabled " +
                                     (c.cameras_enabled ? "true" : "false") + ", platform_file '" + c.platform_file + "')");
  }
  std::vector<Fault> faults;
  for (const std::string& spec : p.template get<std::vector<std::string>>("faults", {})) {
    try {
      faults.push_back(parseFault(spec));
    } catch (const std::invalid_argument& e) {
      p.fail("faults", e.what());
    }
  }
  c.faults = FaultSchedule(std::move(faults));
  readSensorClocks(p, c);
  return c;
}

}  // namespace wheelchair_nav
