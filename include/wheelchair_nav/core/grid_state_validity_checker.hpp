#pragma once
// The inflated grid as OMPL sees it: a 2-D real-vector space bounded by the grid, a state is
// valid on a free cell, motions are checked every half cell (DiscreteMotionValidator).
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "wheelchair_nav/core/cell_traversability.hpp"
#include "wheelchair_nav/core/grid2d.hpp"

namespace wheelchair_nav {

class GridStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// Keeps a reference to `grid`: it must outlive the checker.
  GridStateValidityChecker(const ompl::base::SpaceInformationPtr& si, const Grid2D& grid, CellTraversability rule);

  bool isValid(const ompl::base::State* state) const override;

 private:
  const Grid2D& grid_;
  CellTraversability rule_;
};

/// A set-up SpaceInformation on RealVectorStateSpace(2) with the grid's bounds and a
/// GridStateValidityChecker; motions are checked at motion_resolution_cells * resolution.
/// References `grid`: it must outlive the result.
ompl::base::SpaceInformationPtr makeGridSpaceInformation(const Grid2D& grid, const CellTraversability& rule,
                                                         double motion_resolution_cells = 0.5);

}  // namespace wheelchair_nav
