#pragma once
// The trajectory paths' parameter names (rviz's trails).
#include <limits>
#include <string>
#include <vector>

#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/evaluation/trajectory_trail.hpp"

namespace wheelchair_nav {

struct TrajectoryPathsConfig {
  std::vector<NamedTopic> trails;  // name, odometry topic, frame to draw in (empty: its own)
  TrajectoryTrailConfig trail;
  double publish_period = 0.5;  // s between Path publications
};

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader).
template <typename Params>
TrajectoryPathsConfig readTrajectoryPathsConfig(const Params& p) {
  TrajectoryPathsConfig c;
  c.trails = p.namedTopics("trajectories", {"truth:ground_truth", "encoder:odom:map", "fused:odom_corrected"}, true);
  c.trail.min_distance = p.nonNegative("min_distance", c.trail.min_distance);
  c.trail.min_rotation = p.nonNegative("min_rotation", c.trail.min_rotation);
  const int max_poses = p.intInRange("max_poses", static_cast<int>(c.trail.max_poses), 2, std::numeric_limits<int>::max());
  c.trail.max_poses = static_cast<size_t>(max_poses);
  c.publish_period = p.positive("publish_period", c.publish_period);
  return c;
}

}  // namespace wheelchair_nav
