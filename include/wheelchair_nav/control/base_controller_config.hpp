#pragma once
// The base controller's settings (its nodelet's private parameters, config/base_controller.yaml).
// Not BaseControllerConfig: that is dynamic_reconfigure's (cfg/BaseController.cfg).
#include <string>
#include <vector>

#include "wheelchair_nav/control/obstacle_stop.hpp"
#include "wheelchair_nav/control/path_age_check.hpp"
#include "wheelchair_nav/control/pose_jump_detector.hpp"
#include "wheelchair_nav/control/rotate_translate_controller.hpp"
#include "wheelchair_nav/control/safety_supervisor.hpp"

namespace wheelchair_nav {

struct BaseControllerNodeConfig {
  std::string chair_file;
  std::string chair_name;
  RotateTranslateConfig control;  // the limits from the chair profile
  std::string pose_frame = "odom";
  std::string base_frame = "base_link";
  double control_rate = 20.0;      // Hz
  double transform_timeout = 0.1;  // s to wait for a goal's frame transform
  std::string obstacle_points;     // the obstacle Kinect's cloud topic; empty: no obstacle stop
  ObstacleStopConfig obstacle;
  int obstacle_stride = 4;         // every n-th pixel of every n-th row is checked
  SafetySupervisorConfig safety;   // pose_timeout, obstacle_timeout, clock_timeout, future_tolerance
  PathAgeConfig path_age;          // max_path_age: older paths (and any from before the start) refused
  PoseJumpConfig pose_jump;        // pose_jump_distance, pose_jump_angle: beyond the limits, a jump stops the chair
  /// A limit parameter given but not used: the limits are the chair profile's.
  struct IgnoredLimit {
    std::string name;
    double given, used;
  };
  std::vector<IgnoredLimit> ignored_limits;
};

/// s the chair may drive on before it acts on an obstacle: the view that shows it may be up to
/// obstacle_timeout old, and the command goes out at the next control tick.
inline double stopReactionTime(const BaseControllerNodeConfig& c) {
  return c.safety.obstacle_timeout + 1.0 / c.control_rate;
}

}  // namespace wheelchair_nav
