#pragma once
// Collision checks of straight segments and polylines on a grid by dense sampling: the
// final, planner-independent word on whether a path may be driven.
#include <Eigen/Core>
#include <vector>

#include "wheelchair_nav/core/cell_traversability.hpp"
#include "wheelchair_nav/core/grid2d.hpp"

namespace wheelchair_nav {

/// Default sampling step of the checks as a fraction of the grid resolution: a quarter cell
/// cannot step over a cell (a segment crosses a cell's corner region over at least ~0 length,
/// so this is dense, not exact; corners grazed by less than a quarter cell may be missed).
constexpr double kPathCheckStepCells = 0.25;

/// Every sample a, a + step * d, ..., b (both ends included) lies on a free cell.
/// step <= 0 uses kPathCheckStepCells * grid.resolution.
bool segmentIsFree(const Grid2D& grid, const CellTraversability& rule, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b, double step = 0.0);

/// segmentIsFree for every consecutive pair; a single point is checked alone; empty -> false.
bool pathIsFree(const Grid2D& grid, const CellTraversability& rule, const std::vector<Eigen::Vector2d>& path,
                double step = 0.0);

/// Sum of segment lengths [m].
double pathLength(const std::vector<Eigen::Vector2d>& path);

}  // namespace wheelchair_nav
