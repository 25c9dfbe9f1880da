#pragma once
// Exact Euclidean distance transform of a grid (Felzenszwalb & Huttenlocher's lower envelope
// of parabolas, two 1-D passes): O(cells) whatever the distances, which keeps inflation by a
// large footprint as cheap as by a small one.
#include <vector>

#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

/// Squared distance, in cells^2 between cell centres, from every cell to the nearest cell
/// whose value is >= occupied_threshold (unknown, -1, is not an obstacle here). With no
/// obstacle on the grid every entry is +infinity. Row-major like grid.cells.
std::vector<double> squaredCellDistanceToObstacles(const Grid2D& grid, int occupied_threshold = 50);

}  // namespace wheelchair_nav
