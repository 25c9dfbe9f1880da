#pragma once
// Whether the base controller may drive a path, by its stamp (header.stamp: when it was made,
// for the planner's paths the stamp of the chair's pose they start from). A latched path from
// before the controller started is an old goal replayed (a restarted controller would drive it
// from the old start); one older than max_path_age, or stamped ahead (the one freshness rule),
// was planned from a pose that no longer holds. A stamp of 0 is refused too: its age cannot be
// told, and a latched unstamped path would be replayed to a restarted controller.
#include <string>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

struct PathAgeConfig {
  double max_path_age = 2.0;  ///< s: older paths are refused
  /// "" when valid, else "name: why".
  std::string validate() const {
    return StampFreshness{max_path_age, 0.0}.validate().empty() ? "" : "max_path_age: must be finite and > 0";
  }
};

/// "" when a path stamped `stamp` [s] may be driven at `now` [s] by a controller that started
/// at `started` [s], else why it is refused (for controller_state's reason).
std::string pathAgeProblem(double now, double stamp, double started, const PathAgeConfig& config);

}  // namespace wheelchair_nav
