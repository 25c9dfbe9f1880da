#include "wheelchair_nav/simulation/world_footprints.hpp"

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

/// Applies mark(cell) to every cell overlapping the axis-aligned box [lo, hi].
template <typename Mark>
void forCellsOverlapping(const Grid2D& grid, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Mark mark) {
  const Eigen::Vector2i a = grid.cellOf(lo).cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i b = grid.cellOf(hi).cwiseMin(Eigen::Vector2i(grid.width - 1, grid.height - 1));
  for (int y = a.y(); y <= b.y(); ++y)
    for (int x = a.x(); x <= b.x(); ++x) mark(Eigen::Vector2i(x, y));
}

/// Whether the footprint's interior and the cell's interior intersect (separating axes).
bool overlaps(const Box& box, const Grid2D& grid, const Eigen::Vector2i& cell) {
  const double h = 0.5 * grid.resolution;
  const Eigen::Vector2d center = grid.cellCenter(cell);
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const Eigen::Vector2d half = 0.5 * box.size.head<2>();
  const Eigen::Vector2d d = center - box.center.head<2>();
  // World axes: the box's extent against the cell's.
  if (std::abs(d.x()) >= h + half.x() * std::abs(c) + half.y() * std::abs(s)) return false;
  if (std::abs(d.y()) >= h + half.x() * std::abs(s) + half.y() * std::abs(c)) return false;
  // Box axes: the cell's extent against the box's.
  const Eigen::Vector2d local = inBoxFrame(box, center).cwiseAbs();
  const double cell_extent = h * (std::abs(c) + std::abs(s));
  return local.x() < half.x() + cell_extent && local.y() < half.y() + cell_extent;
}

}  // namespace

void rasterizeFootprints(const World& world, Grid2D& grid) {
  for (const Box& box : world.boxes) {
    const double c = std::abs(std::cos(box.yaw)), s = std::abs(std::sin(box.yaw));
    const Eigen::Vector2d half(0.5 * (box.size.x() * c + box.size.y() * s), 0.5 * (box.size.x() * s + box.size.y() * c));
    const Eigen::Vector2d center = box.center.head<2>();
    forCellsOverlapping(grid, center - half, center + half, [&](const Eigen::Vector2i& cell) {
      if (overlaps(box, grid, cell)) grid.at(cell) = Grid2D::kOccupied;
    });
  }
  for (const Cylinder& cylinder : world.cylinders) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(cylinder.radius);
    forCellsOverlapping(grid, cylinder.center - r, cylinder.center + r, [&](const Eigen::Vector2i& cell) {
      // Distance from the axis to the nearest point of the cell square.
      const Eigen::Vector2d lo = grid.cellCenter(cell) - Eigen::Vector2d::Constant(0.5 * grid.resolution);
      const Eigen::Vector2d nearest = cylinder.center.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(grid.resolution));
      if ((nearest - cylinder.center).norm() < cylinder.radius) grid.at(cell) = Grid2D::kOccupied;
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
