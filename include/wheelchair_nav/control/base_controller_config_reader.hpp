#pragma once
// The base controller's parameter names, for the nodelet (ROS parameters) and the tests and
// tools (config/base_controller.yaml read directly).
#include <string>
#include <utility>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/control/base_controller_config.hpp"
#include "wheelchair_nav/control/chair_limits.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig(); `package_dir`: where the default chair profile is. The
/// velocity and acceleration limits are the chair profile's (chair_file); limit parameters
/// that say otherwise are listed in ignored_limits. Fails on the first invalid parameter.
template <typename Params>
BaseControllerNodeConfig readBaseControllerConfig(const Params& p, const std::string& package_dir) {
  BaseControllerNodeConfig c;
  RotateTranslateConfig& k = c.control;
  c.chair_file = p.nonEmpty("chair_file", package_dir + "/config/chairs/paper.yaml");
  const ChairProfile chair = loadChairProfile(c.chair_file);
  c.chair_name = chair.name;
  k.max_linear_velocity = chair.controller.max_linear_velocity;
  k.max_angular_velocity = chair.controller.max_angular_velocity;
  k.max_linear_acceleration = chair.controller.max_linear_acceleration;
  k.max_angular_acceleration = chair.controller.max_angular_acceleration;
  for (const auto& [name, value] : {std::pair<const char*, double>{"max_linear_velocity", k.max_linear_velocity},
                                    {"max_angular_velocity", k.max_angular_velocity},
                                    {"max_linear_acceleration", k.max_linear_acceleration},
                                    {"max_angular_acceleration", k.max_angular_acceleration}}) {
    const double given = p.get(name, value);
    if (given != value) c.ignored_limits.push_back({name, given, value});
  }
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, k, min_linear_velocity, min_angular_velocity, rotation_gain, translation_gain,
                                 heading_correction_gain, rotate_tolerance, realign_threshold, position_tolerance,
                                 final_heading_tolerance);
  p.require(k.validate());
  p.uniqueFrames({{"pose_frame", c.pose_frame}, {"base_frame", c.base_frame}});
  c.control_rate = p.positive("control_rate", c.control_rate);
  k.max_time_step = 2.0 / c.control_rate;  // a late tick counts as two periods: no skipped acceleration limit
  SafetySupervisorConfig& s = c.safety;
  s.pose_timeout = p.positive("pose_timeout", s.pose_timeout);
  c.transform_timeout = p.tfWait("transform_timeout", c.transform_timeout);
  c.path_age.max_path_age = p.positive("max_path_age", c.path_age.max_path_age);
  c.pose_jump.jump_distance = p.positive("pose_jump_distance", c.pose_jump.jump_distance);
  c.pose_jump.jump_angle = p.positive("pose_jump_angle", c.pose_jump.jump_angle);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, c, obstacle_points, obstacle_stride);
  ObstacleStopConfig& o = c.obstacle;
  o.stop_distance = p.get("stop_distance", o.stop_distance);
  o.front_offset = p.get("footprint_front", o.front_offset);
  o.half_width = p.get("corridor_half_width", o.half_width);
  WHEELCHAIR_NAV_READ_PREFIXED(p, "obstacle_", o, height_min, height_max, min_points, min_valid_fraction);
  if (!(o.min_valid_fraction >= 0.0 && o.min_valid_fraction <= 1.0))
    p.fail("obstacle_min_valid_fraction", "must be in [0, 1], got " + std::to_string(o.min_valid_fraction));
  p.require(o.validate());
  s.obstacle_timeout = p.positive("obstacle_timeout", s.obstacle_timeout);
  if (c.obstacle_stride < 1) p.fail("obstacle_stride", "must be >= 1");
  s.clock_timeout = p.positive("clock_timeout", s.clock_timeout);
  s.future_tolerance = p.nonNegative("future_tolerance", s.future_tolerance);
  s.watch_obstacles = !c.obstacle_points.empty();
  s.stop_distance = o.stop_distance;
  // The obstacle stop must leave room to stop at the chair's limits (chair_limits.hpp).
  if (s.watch_obstacles) p.failOnProblem(stopDistanceProblem(o.stop_distance, k, stopReactionTime(c)));
  return c;
}

}  // namespace wheelchair_nav
