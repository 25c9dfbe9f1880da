#pragma once
// How OMPL checks motions on the grid (see makeGridSpaceInformation).

namespace wheelchair_nav {

enum class GridMotionCheck {
  kExact,    ///< GridMotionValidator: every touched cell free (the final path check's rule)
  kSampled,  ///< OMPL's DiscreteMotionValidator, a state every motion_resolution_cells
};

}  // namespace wheelchair_nav
