#include "wheelchair_nav/core/grid_path_check.hpp"

#include <cmath>

namespace wheelchair_nav {

bool segmentIsFree(const Grid2D& grid, const CellTraversability& rule, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b, double step) {
  if (!(step > 0.0)) step = kPathCheckStepCells * grid.resolution;
  const double length = (b - a).norm();
  if (!std::isfinite(length)) return false;
  const int samples = static_cast<int>(std::ceil(length / step));
  for (int i = 0; i <= samples; ++i) {
    const double t = samples > 0 ? static_cast<double>(i) / samples : 0.0;
    if (!rule.isFree(grid, Eigen::Vector2d(a + t * (b - a)))) return false;
  }
  return true;
}

bool pathIsFree(const Grid2D& grid, const CellTraversability& rule, const std::vector<Eigen::Vector2d>& path,
                double step) {
  if (path.empty()) return false;
  if (path.size() == 1) return rule.isFree(grid, path.front());
  for (size_t i = 1; i < path.size(); ++i)
    if (!segmentIsFree(grid, rule, path[i - 1], path[i], step)) return false;
  return true;
}

double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace wheelchair_nav
