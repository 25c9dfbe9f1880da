#pragma once
// The simulator world seen from above: obstacle footprints as a grid (ground truth for the
// planners' tests and benchmarks) and the exact distance of a point to them (clearance).
#include <Eigen/Core>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/simulation/world.hpp"

namespace wheelchair_nav {

/// Marks Grid2D::kOccupied every cell whose square overlaps (with positive area) a box's or
/// cylinder's footprint, whatever its height; other cells keep their value. Conservative
/// like the octree projection (a cell holding any surface point is occupied), so that every
/// footprint point lies in an occupied cell.
void rasterizeFootprints(const World& world, Grid2D& grid);

/// Distance [m] from a point to the nearest footprint (0 inside one); +infinity without any.
double footprintClearance(const World& world, const Eigen::Vector2d& point);

}  // namespace wheelchair_nav
