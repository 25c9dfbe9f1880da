#include "wheelchair_nav/core/world_footprints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheelchair_nav {

namespace {

/// Point in the box's own axes, relative to its centre.
Eigen::Vector2d inBoxFrame(const Box& box, const Eigen::Vector2d& point) {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const Eigen::Vector2d d = point - box.center.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double boxDistance(const Box& box, const Eigen::Vector2d& point) {
  const Eigen::Vector2d local = inBoxFrame(box, point).cwiseAbs();
  const Eigen::Vector2d outside = (local - 0.5 * box.size.head<2>()).cwiseMax(0.0);
  return outside.norm();
}

double cylinderDistance(const Cylinder& cylinder, const Eigen::Vector2d& point) {
  return std::max(0.0, (point - cylinder.center).norm() - cylinder.radius);
}

/// Applies mark(cell) to every cell whose centre lies in the axis-aligned box [lo, hi].
template <typename Mark>
void forCellsIn(const Grid2D& grid, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Mark mark) {
  const Eigen::Vector2d a = (lo - grid.origin) / grid.resolution - Eigen::Vector2d::Constant(0.5);
  const Eigen::Vector2d b = (hi - grid.origin) / grid.resolution - Eigen::Vector2d::Constant(0.5);
  const int x0 = std::max(0, static_cast<int>(std::ceil(a.x()))), y0 = std::max(0, static_cast<int>(std::ceil(a.y())));
  const int x1 = std::min(grid.width - 1, static_cast<int>(std::floor(b.x())));
  const int y1 = std::min(grid.height - 1, static_cast<int>(std::floor(b.y())));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) mark(Eigen::Vector2i(x, y));
}

}  // namespace

void rasterizeFootprints(const World& world, Grid2D& grid) {
  for (const Box& box : world.boxes) {
    const double c = std::abs(std::cos(box.yaw)), s = std::abs(std::sin(box.yaw));
    const Eigen::Vector2d half(0.5 * (box.size.x() * c + box.size.y() * s), 0.5 * (box.size.x() * s + box.size.y() * c));
    const Eigen::Vector2d center = box.center.head<2>();
    forCellsIn(grid, center - half, center + half, [&](const Eigen::Vector2i& cell) {
      const Eigen::Vector2d local = inBoxFrame(box, grid.cellCenter(cell)).cwiseAbs();
      if (local.x() <= 0.5 * box.size.x() && local.y() <= 0.5 * box.size.y()) grid.at(cell) = Grid2D::kOccupied;
    });
  }
  for (const Cylinder& cylinder : world.cylinders) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(cylinder.radius);
    forCellsIn(grid, cylinder.center - r, cylinder.center + r, [&](const Eigen::Vector2i& cell) {
      if ((grid.cellCenter(cell) - cylinder.center).norm() <= cylinder.radius) grid.at(cell) = Grid2D::kOccupied;
    });
  }
}

double footprintClearance(const World& world, const Eigen::Vector2d& point) {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& box : world.boxes) best = std::min(best, boxDistance(box, point));
  for (const Cylinder& cylinder : world.cylinders) best = std::min(best, cylinderDistance(cylinder, point));
  return best;
}

}  // namespace wheelchair_nav
