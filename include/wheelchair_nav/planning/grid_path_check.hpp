#pragma once
// Collision checks of straight segments and polylines on a grid: the final,
// planner-independent word on whether a path may be driven.
//
// Exact rather than sampled: a segment is free when every cell it touches is free, corners
// and borders included (within 1e-9 cell), so that no sample of it, however dense, can land
// on a blocked cell. A step between two diagonal cell centres therefore needs the two cells
// beside the shared corner free, exactly A*'s no-corner-cutting rule.
#include <Eigen/Core>
#include <vector>

#include "wheelchair_nav/planning/cell_traversability.hpp"
#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

/// Every cell the closed segment [a, b] touches is on the map and free.
bool segmentIsFree(const Grid2D& grid, const CellTraversability& rule, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b);

/// segmentIsFree for every consecutive pair; a single point is checked alone; empty -> false.
bool pathIsFree(const Grid2D& grid, const CellTraversability& rule, const std::vector<Eigen::Vector2d>& path);

/// Sum of segment lengths [m].
double pathLength(const std::vector<Eigen::Vector2d>& path);

}  // namespace wheelchair_nav
