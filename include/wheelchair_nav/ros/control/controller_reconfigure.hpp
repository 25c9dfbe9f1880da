#pragma once
// The base controller's live tuning (cfg/BaseController.cfg) onto its RotateTranslateConfig.
#include <ros/node_handle.h>

#include "wheelchair_nav/BaseControllerConfig.h"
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
  k.max_linear_velocity = c.max_linear_velocity;
  k.max_angular_velocity = c.max_angular_velocity;
  k.max_linear_acceleration = c.max_linear_acceleration;
  k.max_angular_acceleration = c.max_angular_acceleration;
  k.min_linear_velocity = c.min_linear_velocity;
  k.min_angular_velocity = c.min_angular_velocity;
  k.rotation_gain = c.rotation_gain;
  k.translation_gain = c.translation_gain;
  k.heading_correction_gain = c.heading_correction_gain;
  k.rotate_tolerance = c.rotate_tolerance;
  k.realign_threshold = c.realign_threshold;
  k.position_tolerance = c.position_tolerance;
  k.final_heading_tolerance = c.final_heading_tolerance;
  return k;
}

}  // namespace wheelchair_nav
