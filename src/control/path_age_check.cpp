#include "wheelchair_nav/control/path_age_check.hpp"

#include <cstdio>

namespace wheelchair_nav {

std::string pathAgeProblem(double now, double stamp, double started, const PathAgeConfig& config) {
  if (stamp == 0.0)
    return "path refused: unstamped path (header.stamp 0): its age cannot be told; stamp it, e.g. rostopic pub -s "
           "or header.stamp: now";
  char why[200];
  if (stamp < started) {
    std::snprintf(why, sizeof why, "path refused: stamped %.3f s before the controller started (an old goal replayed?)",
                  started - stamp);
    return why;
  }
  const StampFreshness rule{config.max_path_age, StampFreshness().future_tolerance};
  switch (stampAge(now, stamp, rule)) {
    case StampAge::kFresh:
      return "";
    case StampAge::kOld:
      std::snprintf(why, sizeof why, "path refused: %.3f s old (max_path_age %.3f s)", now - stamp, config.max_path_age);
      return why;
    case StampAge::kFuture:
      std::snprintf(why, sizeof why, "path refused: stamped %.3f s in the future (tolerance %.3f s)", stamp - now,
                    rule.future_tolerance);
      return why;
  }
  return "path refused";
}

}  // namespace wheelchair_nav
