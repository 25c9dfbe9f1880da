#include "wheelchair_nav/simulation/random_clutter.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace wheelchair_nav {

std::string ClutterConfig::validate() const {
  std::ostringstream why;
  if (!area_min.allFinite() || !area_max.allFinite() || !(area_max.x() > area_min.x()) ||
      !(area_max.y() > area_min.y()))
    why << "area_max: must be finite and > area_min";
  else if (boxes < 0) why << "boxes: must be >= 0, got " << boxes;
  else if (cylinders < 0) why << "cylinders: must be >= 0, got " << cylinders;
  else if (!(box_side_min > 0.0 && box_side_max >= box_side_min && std::isfinite(box_side_max)))
    why << "box_side_min/box_side_max: need 0 < min <= max, got " << box_side_min << ", " << box_side_max;
  else if (!(cylinder_radius_min > 0.0 && cylinder_radius_max >= cylinder_radius_min &&
             std::isfinite(cylinder_radius_max)))
    why << "cylinder_radius_min/cylinder_radius_max: need 0 < min <= max, got " << cylinder_radius_min << ", "
        << cylinder_radius_max;
  else if (!(obstacle_height > 0.0 && std::isfinite(obstacle_height)))
    why << "obstacle_height: must be > 0, got " << obstacle_height;
  return why.str();
}

World randomClutterWorld(const ClutterConfig& config, uint64_t seed) {
  const std::string why = config.validate();
  if (!why.empty()) throw std::invalid_argument("ClutterConfig: " + why);
  std::mt19937_64 rng(seed);  // the engine's sequence is fixed by the standard
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  World world;
  world.name = "random_clutter_" + std::to_string(seed);
  for (int i = 0; i < config.boxes; ++i) {
    Box box;
    box.center = Eigen::Vector3d(uniform(config.area_min.x(), config.area_max.x()),
                                 uniform(config.area_min.y(), config.area_max.y()), 0.5 * config.obstacle_height);
    box.size = Eigen::Vector3d(uniform(config.box_side_min, config.box_side_max),
                               uniform(config.box_side_min, config.box_side_max), config.obstacle_height);
    box.yaw = uniform(0.0, 3.14159265358979323846);
    world.boxes.push_back(box);
  }
  for (int i = 0; i < config.cylinders; ++i) {
    Cylinder cylinder;
    cylinder.center = Eigen::Vector2d(uniform(config.area_min.x(), config.area_max.x()),
                                      uniform(config.area_min.y(), config.area_max.y()));
    cylinder.z_min = 0.0;
    cylinder.z_max = config.obstacle_height;
    cylinder.radius = uniform(config.cylinder_radius_min, config.cylinder_radius_max);
    world.cylinders.push_back(cylinder);
  }
  return world;
}

}  // namespace wheelchair_nav
