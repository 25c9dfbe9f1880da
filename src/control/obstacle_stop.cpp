#include "wheelchair_nav/control/obstacle_stop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wheelchair_nav {

std::string ObstacleStopConfig::validate() const {
  const auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(stop_distance) || stop_distance <= 0.0) return "stop_distance: must be finite and > 0";
  if (bad(front_offset) || front_offset < 0.0) return "front_offset: must be finite and >= 0";
  if (bad(half_width) || half_width <= 0.0) return "half_width: must be finite and > 0";
  if (bad(height_min) || bad(height_max) || height_max <= height_min) return "height_max: must be above height_min";
  if (min_points < 1) return "min_points: must be >= 1";
  if (!(min_valid_fraction >= 0.0 && min_valid_fraction <= 1.0)) return "min_valid_fraction: must be in [0, 1]";
  return "";
}

std::string obstacleViewProblem(size_t valid, size_t sampled, const ObstacleStopConfig& c) {
  if (sampled == 0) return "an empty cloud";
  const double fraction = static_cast<double>(valid) / static_cast<double>(sampled);
  if (fraction >= c.min_valid_fraction) return "";
  char why[96];
  std::snprintf(why, sizeof why, "%.0f%% valid points (needs %.0f%%): a blind or covered camera?", 100.0 * fraction,
                100.0 * c.min_valid_fraction);
  return why;
}

size_t stridedSampleCount(uint32_t width, uint32_t height, int stride) {
  if (height <= 1) return width * static_cast<size_t>(height);
  const size_t s = static_cast<size_t>(std::max(stride, 1));
  return ((width + s - 1) / s) * ((height + s - 1) / s);
}

double obstacleDistanceAhead(const std::vector<Eigen::Vector3f>& points, const ObstacleStopConfig& c) {
  std::vector<double> ahead;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite() || p.z() < c.height_min || p.z() > c.height_max || std::abs(p.y()) > c.half_width) continue;
    const double d = p.x() - c.front_offset;
    if (d >= -0.05 && d < c.stop_distance) ahead.push_back(std::max(d, 0.0));  // touching counts as 0
  }
  if (static_cast<int>(ahead.size()) < c.min_points) return std::numeric_limits<double>::infinity();
  std::nth_element(ahead.begin(), ahead.begin() + (c.min_points - 1), ahead.end());
  return ahead[c.min_points - 1];
}

}  // namespace wheelchair_nav
