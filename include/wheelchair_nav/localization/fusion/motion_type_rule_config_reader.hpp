#pragma once
// The motion type rule's parameter names, one pair for the EKF (which applies the rule online)
// and the covariance calibration (which must split its samples by the same rule).
#include "wheelchair_nav/localization/fusion/motion_covariances.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig(). Keys not given keep `rule`'s values; the caller's
/// validate() checks them.
template <typename Params>
MotionTypeRule readMotionTypeRule(const Params& p, MotionTypeRule rule) {
  rule.rotation_threshold_rad_per_m = p.get("rotation_threshold_rad_per_m", rule.rotation_threshold_rad_per_m);
  rule.min_rotation_rad = p.get("min_rotation_rad", rule.min_rotation_rad);
  return rule;
}

}  // namespace wheelchair_nav
