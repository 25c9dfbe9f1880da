#pragma once
// The simulated lab's settings (the simulator nodelet's private parameters; their defaults are
// those of launch/sim.launch, the simulator has no YAML file of its own).
#include <cstdint>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/simulation/fault_schedule.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/simulation/sensor_clock.hpp"
#include "wheelchair_nav/simulation/simulation_scheduler.hpp"

namespace wheelchair_nav {

struct SimulatorConfig {
  std::string world_file;
  uint64_t seed = 1;
  double real_time_factor = 1.0;  // 0: as fast as possible
  SimulationRates rates;
  bool cameras_enabled = true;
  int encoder_counter_bits = 32;
  int64_t encoder_initial_ticks = 0;  // counters start here (tests start them near a wrap)
  // encoder_output: wheel_encoders (counters), joint_states (the wheel angles in rad, as a
  // ros_control robot's joint_state_controller publishes them) or both.
  bool publish_wheel_encoders = true, publish_joint_states = false;
  std::string left_wheel_joint = "left_wheel_joint", right_wheel_joint = "right_wheel_joint";
  // Cameras whose mount (base -> link -> optical) goes on /tf with each of their frames, as some
  // drivers publish it, instead of on /tf_static.
  std::vector<std::string> extrinsics_on_tf;
  double glitch_time = -1.0;          // s of sim time; < 0: no injected glitch
  int64_t glitch_ticks = 100000;
  double mocap_position_noise = 0.0003;  // m
  double mocap_yaw_noise = 0.0005;       // rad
  std::string base_frame = "base_link";
  std::string mocap_frame = "mocap";
  std::string mocap_body_frame = "wheelchair";
  // The odometry's map frame sits at the start pose in the mocap frame: published (static) so
  // that rviz draws the truth with the estimates. Empty: not published.
  std::string map_frame = "map";
  std::string platform_file;
  PlatformModel platform;  // the truth: what the floor does and where the Kinects really are
  // The chair profile: what the chair's software is told. Its Kinect mounts are the extrinsics
  // published on tf_static (what a URDF on a real chair would give); they may differ from the
  // platform's, with which the Kinects are rendered.
  std::string chair_file;
  ChairProfile chair;
  // Lockstep (LockstepGate): after each camera frame, wait up to lockstep_timeout wall seconds
  // for every topic in lockstep_topics.
  bool lockstep = false;
  std::vector<std::string> lockstep_topics{"odom_camera/depth/points", "obstacle_camera/depth/points"};  // as sim.launch
  double lockstep_timeout = 1.0;
  FaultSchedule faults;
  // The drivers' clocks (issue 23; default exact): the Kinects stamp a frame on arrival
  // (camera_latency, camera_jitter, camera_drop_probability, camera_late_probability,
  // camera_late_delay; every camera its own stream) on a clock clock_offset ahead of the
  // encoders'; the encoders stamp with encoder_jitter. ground_truth keeps exact stamps.
  SensorClockParams camera_clock, encoder_clock;

  /// Whether `camera`'s mount goes on /tf with its frames (extrinsics_on_tf), not /tf_static.
  bool extrinsicsOnTf(const std::string& camera) const {
    for (const std::string& name : extrinsics_on_tf)
      if (name == camera) return true;
    return false;
  }
};

}  // namespace wheelchair_nav
