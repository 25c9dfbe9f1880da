#include "wheelchair_nav/mapping/grid2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wheelchair_nav {

Grid2D::Grid2D(int width_cells, int height_cells, double resolution_m, const Eigen::Vector2d& origin_m, int8_t fill)
    : width(width_cells), height(height_cells), resolution(resolution_m), origin(origin_m) {
  if (width < 1) throw std::invalid_argument("Grid2D: width must be >= 1, got " + std::to_string(width));
  if (height < 1) throw std::invalid_argument("Grid2D: height must be >= 1, got " + std::to_string(height));
  if (!(resolution > 0.0 && std::isfinite(resolution)))
    throw std::invalid_argument("Grid2D: resolution must be > 0, got " + std::to_string(resolution));
  if (!origin.allFinite()) throw std::invalid_argument("Grid2D: origin must be finite");
  if (static_cast<long long>(width) * height > std::numeric_limits<int>::max())
    throw std::invalid_argument("Grid2D: width * height exceeds the int index range");
  cells.assign(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
}

Grid2D Grid2D::covering(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double resolution_m, int8_t fill) {
  if (!(resolution_m > 0.0 && std::isfinite(resolution_m)))
    throw std::invalid_argument("Grid2D::covering: resolution must be > 0, got " + std::to_string(resolution_m));
  if (!min.allFinite() || !max.allFinite() || !(max.x() > min.x()) || !(max.y() > min.y()))
    throw std::invalid_argument("Grid2D::covering: bounding box must be finite with max > min");
  // A small tolerance keeps box edges that are (numerically) on a multiple of the resolution
  // from adding a whole row of cells.
  constexpr double kSnap = 1e-9;
  const Eigen::Vector2d lo = (min / resolution_m).array().unaryExpr([](double v) { return std::floor(v + kSnap); });
  const Eigen::Vector2d hi = (max / resolution_m).array().unaryExpr([](double v) { return std::ceil(v - kSnap); });
  const Eigen::Vector2d cells_xy = (hi - lo).cwiseMax(1.0);
  return Grid2D(static_cast<int>(cells_xy.x()), static_cast<int>(cells_xy.y()), resolution_m, lo * resolution_m, fill);
}

Eigen::Vector2i Grid2D::cellOf(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d f = (point - origin) / resolution;
  // Clamp before the cast: far-away (or non-finite) points must not overflow int.
  constexpr double kLimit = 1e9;
  const double fx = std::isfinite(f.x()) ? std::clamp(std::floor(f.x()), -kLimit, kLimit) : -kLimit;
  const double fy = std::isfinite(f.y()) ? std::clamp(std::floor(f.y()), -kLimit, kLimit) : -kLimit;
  return {static_cast<int>(fx), static_cast<int>(fy)};
}

}  // namespace wheelchair_nav
