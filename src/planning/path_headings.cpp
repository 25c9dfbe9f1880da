#include "wheelchair_nav/planning/path_headings.hpp"

#include <cmath>
#include <optional>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

namespace {
/// Shorter segments have no direction worth giving (the smoother can repeat a waypoint).
constexpr double kMinSegmentLength = 1e-6;  // m
}  // namespace

std::vector<double> pathHeadings(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw) {
  const size_t n = waypoints.size();
  std::vector<double> yaws(n, NAN);
  std::optional<double> first_segment, previous;
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = waypoints[i + 1] - waypoints[i];
    if (d.norm() > kMinSegmentLength) {
      previous = std::atan2(d.y(), d.x());
      if (!first_segment) first_segment = previous;
    }
    if (previous) yaws[i] = *previous;
  }
  const double fallback = std::isfinite(final_yaw) ? final_yaw : std::isfinite(start_yaw) ? start_yaw : 0.0;
  if (!first_segment) return std::vector<double>(n, normalizeAngle(fallback));
  for (size_t i = 0; i + 1 < n && std::isnan(yaws[i]); ++i) yaws[i] = *first_segment;
  yaws[n - 1] = std::isfinite(final_yaw) ? normalizeAngle(final_yaw) : *previous;
  return yaws;
}

}  // namespace wheelchair_nav
