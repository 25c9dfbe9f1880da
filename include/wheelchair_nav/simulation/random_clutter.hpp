#pragma once
// Seeded random clutter (boxes and cylinders) for planner tests and benchmarks: the same
// seed gives the same world on every machine (own uniform mapping, not <random>'s
// implementation-defined distributions).
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "wheelchair_nav/simulation/world.hpp"

namespace wheelchair_nav {

struct ClutterConfig {
  Eigen::Vector2d area_min{0.0, 0.0};    ///< obstacle centres are drawn in [area_min, area_max]
  Eigen::Vector2d area_max{10.0, 10.0};
  int boxes = 12;
  int cylinders = 8;
  double box_side_min = 0.3;  ///< m, each side drawn in [min, max], yaw in [0, pi)
  double box_side_max = 1.2;
  double cylinder_radius_min = 0.1;
  double cylinder_radius_max = 0.4;
  double obstacle_height = 1.0;  ///< m, all stand on z = 0
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

/// Throws std::invalid_argument naming the bad parameter.
World randomClutterWorld(const ClutterConfig& config, uint64_t seed);

}  // namespace wheelchair_nav
