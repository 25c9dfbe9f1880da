#include "wheelchair_nav/ros/control/obstacle_view_gate.hpp"

namespace wheelchair_nav {

std::string ObstacleViewGate::problem(const sensor_msgs::PointCloud2& msg, const std::vector<Eigen::Vector3f>& points) {
  const std::string blind = obstacleViewProblem(points.size(), stridedSampleCount(msg.width, msg.height, stride_), config_);
  // Every frame goes through the gate: it is the previous one for the next.
  const bool frozen = frozen_.repeatsPrevious(points.data(), points.size() * sizeof(Eigen::Vector3f),
                                              points.empty() ? no_return_ : a_return_);
  if (!blind.empty()) return blind;
  return frozen ? "the same frame again (a frozen camera)" : "";
}

}  // namespace wheelchair_nav
