#include "wheelchair_nav/planning/grid_state_validity_checker.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

#include "wheelchair_nav/planning/grid_motion_validator.hpp"

namespace wheelchair_nav {

namespace ob = ompl::base;

GridStateValidityChecker::GridStateValidityChecker(const ob::SpaceInformationPtr& si, const Grid2D& grid,
                                                   CellTraversability rule)
    : ob::StateValidityChecker(si), grid_(grid), rule_(rule) {}

bool GridStateValidityChecker::isValid(const ob::State* state) const {
  const auto* xy = state->as<ob::RealVectorStateSpace::StateType>();
  return rule_.isFree(grid_, Eigen::Vector2d(xy->values[0], xy->values[1]));
}

ob::SpaceInformationPtr makeGridSpaceInformation(const Grid2D& grid, const CellTraversability& rule,
                                                 GridMotionCheck motion_check, double motion_resolution_cells) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const Eigen::Vector2d max = grid.maxCorner();
  bounds.setLow(0, grid.origin.x());
  bounds.setLow(1, grid.origin.y());
  bounds.setHigh(0, max.x());
  bounds.setHigh(1, max.y());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GridStateValidityChecker>(si, grid, rule));
  // OMPL's resolution is a fraction of the space's extent (its diagonal here).
  si->setStateValidityCheckingResolution(motion_resolution_cells * grid.resolution / space->getMaximumExtent());
  if (motion_check == GridMotionCheck::kExact)
    si->setMotionValidator(std::make_shared<GridMotionValidator>(si, grid, rule, motion_resolution_cells));
  si->setup();
  return si;
}

}  // namespace wheelchair_nav
