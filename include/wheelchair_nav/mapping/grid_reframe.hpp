#pragma once
// Moving a grid's cells to another extent (origin and size) at the same resolution: what a
// growing or rolling map does when it is re-made, and what a planner does to reach a goal
// beyond the map. Cells keep their world position; cells new to the grid get a fill value.
#include <Eigen/Geometry>
#include <vector>

#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

/// Cell rectangle [first, last] (inclusive) of a grid; empty when any last < first.
struct CellRange {
  Eigen::Vector2i first{0, 0}, last{-1, -1};
  bool empty() const { return (last.array() < first.array()).any(); }
};

/// A grid at `grid`'s resolution with its origin at extent.min() and extent.sizes() rounded
/// to whole cells, every cell that `grid` also covers copied over (same world position), the
/// others `fill`. *kept (optional) gets the copied cells' range in
/// the new grid. Throws std::invalid_argument unless the two origins differ by whole cells.
Grid2D reframed(const Grid2D& grid, const Eigen::AlignedBox2d& extent, int8_t fill = Grid2D::kUnknown,
                CellRange* kept = nullptr);

/// The cells of a width x height grid outside `kept` as at most four rectangles (all of it
/// when kept is empty).
std::vector<CellRange> cellsOutside(int width, int height, const CellRange& kept);

/// `grid` itself when every point lies at least `margin` m inside it, else the grid grown (by
/// reframed(), unknown cells) to cover them with that margin, unless that would take more than
/// max_cells cells: then `grid` itself (the caller's off-map point stays off the map).
Grid2D coveringPoints(const Grid2D& grid, const std::vector<Eigen::Vector2d>& points, double margin,
                      long long max_cells);

}  // namespace wheelchair_nav
