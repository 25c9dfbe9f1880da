#pragma once
// The controller's last line of defence for the person on board: whatever the map and the
// plan say, the chair does not drive into something the obstacle Kinect sees right ahead.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace wheelchair_nav {

struct ObstacleStopConfig {
  double stop_distance = 0.65;  ///< m: something nearer than this ahead of the footprint's front stops forward motion
  double front_offset = 0.45;   ///< m from base_link to the footprint's front
  double half_width = 0.40;     ///< m: half the chair's width plus a margin (the corridor swept ahead)
  double height_min = 0.10;     ///< m above the floor: lower points are the floor
  double height_max = 1.50;     ///< m: the chair and its user
  int min_points = 15;          ///< the min_points-th nearest point counts: single noisy returns do not stop the chair
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

/// Distance [m] from the footprint's front to the obstacle ahead in the corridor (points in
/// base_link, x forward, z up), or +infinity when fewer than min_points lie in it within
/// stop_distance. Non-finite points are ignored.
double obstacleDistanceAhead(const std::vector<Eigen::Vector3f>& points_in_base, const ObstacleStopConfig& config);

}  // namespace wheelchair_nav
