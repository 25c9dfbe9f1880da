#pragma once
// The drive watchdog's parameter names (config/drive_watchdog.yaml).
#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/control/drive_watchdog.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader); fails on an invalid value.
template <typename Params>
DriveWatchdogConfig readDriveWatchdogConfig(const Params& p) {
  DriveWatchdogConfig c;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, c, timeout, future_tolerance, rate);
  p.require(c.validate());
  return c;
}

}  // namespace wheelchair_nav
