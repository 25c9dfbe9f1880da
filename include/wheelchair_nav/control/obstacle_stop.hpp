#pragma once
// The controller's last line of defence for the person on board: whatever the map and the
// plan say, the chair does not drive into something the obstacle Kinect sees right ahead.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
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
  /// A cloud with fewer valid (finite) points among those sampled is no view: a covered lens,
  /// a surface nearer than the Kinect's 0.5 m minimum, an all-NaN or empty cloud. 0: off.
  double min_valid_fraction = 0.1;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

/// Why a cloud with `valid` finite points of the `sampled` ones is no view of what is ahead
/// ("" when it is one): it must not count as "nothing ahead"; the last real view ages instead.
std::string obstacleViewProblem(size_t valid, size_t sampled, const ObstacleStopConfig& config);

/// How many points a stride samples of a width x height cloud: organised (height > 1) every
/// stride-th pixel of every stride-th row, else every point (as stridedFinitePoints reads it).
size_t stridedSampleCount(uint32_t width, uint32_t height, int stride);

/// Distance [m] from the footprint's front to the obstacle ahead in the corridor (points in
/// base_link, x forward, z up), or +infinity when fewer than min_points lie in it within
/// stop_distance. Non-finite points are ignored.
double obstacleDistanceAhead(const std::vector<Eigen::Vector3f>& points_in_base, const ObstacleStopConfig& config);

}  // namespace wheelchair_nav
