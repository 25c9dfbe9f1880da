#pragma once
// The inflated grid as OMPL sees it: a 2-D real-vector space bounded by the grid, a state is
// valid on a free cell.
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/planning/grid_motion_check.hpp"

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

/// A set-up SpaceInformation on RealVectorStateSpace(2) with the grid's bounds, a
/// GridStateValidityChecker and the chosen motion check (its resolution, also OMPL's state
/// checking resolution, is motion_resolution_cells * grid.resolution).
/// References `grid`: it must outlive the result.
ompl::base::SpaceInformationPtr makeGridSpaceInformation(const Grid2D& grid, const CellTraversability& rule,
                                                         GridMotionCheck motion_check = GridMotionCheck::kExact,
                                                         double motion_resolution_cells = 0.5);

}  // namespace wheelchair_nav
