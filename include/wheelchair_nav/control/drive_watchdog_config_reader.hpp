#pragma once
// The drive watchdog's parameter names (config/drive_watchdog.yaml) and its chair profile
// (chair_file: the accelerations of the ramp after a zero).
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/control/drive_watchdog.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader); `package_dir`: where the
/// default chair profile is. Fails on an invalid value, naming it.
template <typename Params>
DriveWatchdogConfig readDriveWatchdogConfig(const Params& p, const std::string& package_dir) {
  DriveWatchdogConfig c;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, c, timeout, future_tolerance, rate);
  const std::string chair_file = p.nonEmpty("chair_file", package_dir + "/config/chairs/paper.yaml");
  try {
    const ChairProfile chair = loadChairProfile(chair_file);
    c.max_linear_acceleration = chair.controller.max_linear_acceleration;
    c.max_angular_acceleration = chair.controller.max_angular_acceleration;
  } catch (const std::exception& e) {
    p.fail("chair_file", e.what());
  }
  p.require(c.validate());
  return c;
}

}  // namespace wheelchair_nav
