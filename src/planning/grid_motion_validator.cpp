#include "wheelchair_nav/planning/grid_motion_validator.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

#include "wheelchair_nav/planning/grid_path_check.hpp"

namespace wheelchair_nav {

namespace ob = ompl::base;

namespace {

Eigen::Vector2d pointOf(const ob::State* state) {
  const auto* xy = state->as<ob::RealVectorStateSpace::StateType>();
  return {xy->values[0], xy->values[1]};
}

}  // namespace

GridMotionValidator::GridMotionValidator(const ob::SpaceInformationPtr& si, const Grid2D& grid,
                                         CellTraversability rule, double resolution_cells)
    : ob::MotionValidator(si), grid_(grid), rule_(rule), step_(resolution_cells * grid.resolution) {}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool free = segmentIsFree(grid_, rule_, pointOf(s1), pointOf(s2));
  if (free) ++valid_;
  else ++invalid_;
  return free;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& last_valid) const {
  const Eigen::Vector2d a = pointOf(s1), b = pointOf(s2);
  if (segmentIsFree(grid_, rule_, a, b)) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // Walk in steps until the sub-segment from s1 stops being free; report the last good one.
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_)));
  double good = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (!segmentIsFree(grid_, rule_, a, a + t * (b - a))) break;
    good = t;
  }
  last_valid.second = good;
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, good, last_valid.first);
  return false;
}

}  // namespace wheelchair_nav
