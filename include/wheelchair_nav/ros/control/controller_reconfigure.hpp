#pragma once
// The base controller's live tuning (cfg/BaseController.cfg) onto its RotateTranslateConfig.
#include <ros/node_handle.h>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/BaseControllerConfig.h"
#include "wheelchair_nav/control/base_controller_config.hpp"
#include "wheelchair_nav/control/chair_limits.hpp"
#include "wheelchair_nav/control/rotate_translate_controller.hpp"

namespace wheelchair_nav {

/// dynamic_reconfigure starts from the private parameters of the same names: they get the
/// limits in use (the chair profile's), else its defaults would replace them at the first callback.
inline void setReconfigureLimits(ros::NodeHandle& private_nh, const RotateTranslateConfig& k) {
  private_nh.setParam("max_linear_velocity", k.max_linear_velocity);
  private_nh.setParam("max_angular_velocity", k.max_angular_velocity);
  private_nh.setParam("max_linear_acceleration", k.max_linear_acceleration);
  private_nh.setParam("max_angular_acceleration", k.max_angular_acceleration);
}

/// `k` with the reconfigured limits and gains.
inline RotateTranslateConfig reconfigured(RotateTranslateConfig k, const BaseControllerConfig& c) {
  WHEELCHAIR_NAV_COPY_SAME_NAMED(c, k, max_linear_velocity, max_angular_velocity, max_linear_acceleration,
                                 max_angular_acceleration, min_linear_velocity, min_angular_velocity, rotation_gain,
                                 translation_gain, heading_correction_gain, rotate_tolerance, realign_threshold,
                                 position_tolerance, final_heading_tolerance);
  return k;
}

/// A live retuning within the chair: `c` onto `current`, its limits clamped to the chair
/// profile's (`node.control`, read at start-up), refused (`refused`: why) when invalid or when
/// the obstacle stop's stop_distance would not cover the stopping distance of the new limits.
struct ReconfigureOutcome {
  RotateTranslateConfig config;
  std::vector<ClampedLimit> clamped;
  std::string refused;
};
inline ReconfigureOutcome reconfiguredWithinChair(const RotateTranslateConfig& current, const BaseControllerConfig& c,
                                                  const BaseControllerNodeConfig& node) {
  ReconfigureOutcome r{reconfigured(current, c), {}, ""};
  r.clamped = clampToChairLimits(r.config, node.control);
  r.refused = r.config.validate();
  if (r.refused.empty() && node.safety.watch_obstacles)
    r.refused = stopDistanceProblem(node.obstacle.stop_distance, r.config, stopReactionTime(node));
  return r;
}

/// The values in force back into `c`: the server reports them (a clamped or refused request
/// reads back as what the controller uses).
inline void reportInForce(BaseControllerConfig& c, const RotateTranslateConfig& k) {
  WHEELCHAIR_NAV_COPY_SAME_NAMED(k, c, max_linear_velocity, max_angular_velocity, max_linear_acceleration,
                                 max_angular_acceleration, min_linear_velocity, min_angular_velocity, rotation_gain,
                                 translation_gain, heading_correction_gain, rotate_tolerance, realign_threshold,
                                 position_tolerance, final_heading_tolerance);
}

}  // namespace wheelchair_nav
