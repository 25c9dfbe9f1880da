#include "wheelchair_nav/planning/grid_path_check.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wheelchair_nav {

namespace {

/// Tolerance in cells: a segment this close to a cell counts as touching it.
constexpr double kTouch = 1e-9;

}  // namespace

bool segmentIsFree(const Grid2D& grid, const CellTraversability& rule, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b) {
  if (!a.allFinite() || !b.allFinite()) return false;
  // In cell units; column by column from left to right.
  Eigen::Vector2d p = (a - grid.origin) / grid.resolution;
  Eigen::Vector2d q = (b - grid.origin) / grid.resolution;
  if (p.x() > q.x()) std::swap(p, q);
  // Anything leaving the map collides; this also bounds the loops below.
  const Eigen::Vector2d lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  if (lo.x() < kTouch || lo.y() < kTouch || hi.x() > grid.width - kTouch || hi.y() > grid.height - kTouch) {
    // Touching the outer border (or beyond) means touching an off-map cell.
    return false;
  }
  const double dx = q.x() - p.x();
  const double slope = dx > 0.0 ? (q.y() - p.y()) / dx : 0.0;
  const int first_column = static_cast<int>(std::floor(p.x() - kTouch));
  const int last_column = static_cast<int>(std::floor(q.x() + kTouch));
  for (int column = first_column; column <= last_column; ++column) {
    // The part of the segment over this column (widened by the tolerance).
    const double x0 = std::max(p.x(), column - kTouch);
    const double x1 = std::min(q.x(), column + 1.0 + kTouch);
    double y0, y1;
    if (dx > 0.0) {
      y0 = p.y() + (x0 - p.x()) * slope;
      y1 = p.y() + (x1 - p.x()) * slope;
    } else {
      y0 = p.y();
      y1 = q.y();
    }
    const int first_row = static_cast<int>(std::floor(std::min(y0, y1) - kTouch));
    const int last_row = static_cast<int>(std::floor(std::max(y0, y1) + kTouch));
    for (int row = first_row; row <= last_row; ++row)
      if (!rule.isFree(grid, Eigen::Vector2i(column, row))) return false;
  }
  return true;
}

bool pathIsFree(const Grid2D& grid, const CellTraversability& rule, const std::vector<Eigen::Vector2d>& path) {
  if (path.empty()) return false;
  if (path.size() == 1) return rule.isFree(grid, path.front());
  for (size_t i = 1; i < path.size(); ++i)
    if (!segmentIsFree(grid, rule, path[i - 1], path[i])) return false;
  return true;
}

double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace wheelchair_nav
