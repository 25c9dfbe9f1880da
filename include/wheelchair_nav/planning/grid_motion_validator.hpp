#pragma once
// OMPL motion validator with the exact grid segment check (segmentIsFree), so that what
// OMPL's shortcutting and RRT* accept is exactly what the final path check accepts: with
// OMPL's sampled DiscreteMotionValidator a shortcut may clip a cell corner between two
// samples and then fail that check, wasting the smoothing.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

class GridMotionValidator : public ompl::base::MotionValidator {
 public:
  /// Keeps a reference to `grid`: it must outlive the validator. `resolution_cells` is the
  /// step at which the last valid state along an invalid motion is searched.
  GridMotionValidator(const ompl::base::SpaceInformationPtr& si, const Grid2D& grid, CellTraversability rule,
                      double resolution_cells);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const Grid2D& grid_;
  CellTraversability rule_;
  double step_;  ///< m
};

}  // namespace wheelchair_nav
