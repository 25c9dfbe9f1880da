#include "wheelchair_nav/ros/control/obstacle_view_gate.hpp"

#include <cstdio>
#include <limits>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

std::string ObstacleViewGate::problem(const sensor_msgs::PointCloud2& msg, const std::vector<Eigen::Vector3f>& points,
                                      double now) {
  const double stamp = msg.header.stamp.toSec();
  const StampFreshness ahead_only{std::numeric_limits<double>::infinity(), future_tolerance_};
  if (stampAge(now, stamp, ahead_only) == StampAge::kFuture) {
    char why[64];
    std::snprintf(why, sizeof why, "stamped %.2f s in the future", stamp - now);
    return why;
  }
  const std::string blind = obstacleViewProblem(points.size(), stridedSampleCount(msg.width, msg.height, stride_), config_);
  // Every frame goes through the gate: it is the previous one for the next.
  const bool frozen = frozen_.repeatsPrevious(points.data(), points.size() * sizeof(Eigen::Vector3f),
                                              points.empty() ? no_return_ : a_return_);
  if (!blind.empty()) return blind;
  return frozen ? "the same frame again (a frozen camera)" : "";
}

}  // namespace wheelchair_nav
