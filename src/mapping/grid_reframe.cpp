#include "wheelchair_nav/mapping/grid_reframe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

Grid2D reframed(const Grid2D& grid, const Eigen::AlignedBox2d& extent, int8_t fill, CellRange* kept) {
  if (extent.isEmpty() || !extent.min().allFinite() || !extent.max().allFinite())
    throw std::invalid_argument("reframed: the extent must be finite and not empty");
  const Eigen::Vector2d size_cells = (extent.sizes() / grid.resolution).array().round().cwiseMax(1.0);
  Grid2D out(static_cast<int>(size_cells.x()), static_cast<int>(size_cells.y()), grid.resolution, extent.min(), fill);
  const Eigen::Vector2d shift_cells = (grid.origin - out.origin) / grid.resolution;
  const Eigen::Vector2d rounded = shift_cells.array().round();
  if ((shift_cells - rounded).cwiseAbs().maxCoeff() > 1e-6)
    throw std::invalid_argument("reframed: the grids' origins do not differ by whole cells");
  // Cell (x, y) of `grid` is cell (x, y) + shift of `out`.
  const Eigen::Vector2i shift = rounded.cast<int>();
  CellRange range;
  range.first = shift.cwiseMax(Eigen::Vector2i(0, 0));
  range.last = (shift + Eigen::Vector2i(grid.width - 1, grid.height - 1)).cwiseMin(Eigen::Vector2i(out.width - 1, out.height - 1));
  if (!range.empty()) {
    const int row_cells = range.last.x() - range.first.x() + 1;
    for (int y = range.first.y(); y <= range.last.y(); ++y) {
      const auto from = grid.cells.begin() + grid.index(range.first.x() - shift.x(), y - shift.y());
      std::copy_n(from, row_cells, out.cells.begin() + out.index(range.first.x(), y));
    }
  }
  if (kept) *kept = range;
  return out;
}

std::vector<CellRange> cellsOutside(int width, int height, const CellRange& kept) {
  const Eigen::Vector2i last_cell(width - 1, height - 1);
  if (kept.empty()) return {CellRange{Eigen::Vector2i(0, 0), last_cell}};
  std::vector<CellRange> out;
  const auto add = [&](int x0, int y0, int x1, int y1) {
    const CellRange r{Eigen::Vector2i(x0, y0), Eigen::Vector2i(x1, y1)};
    if (!r.empty()) out.push_back(r);
  };
  add(0, 0, width - 1, kept.first.y() - 1);                                      // below
  add(0, kept.last.y() + 1, width - 1, height - 1);                              // above
  add(0, kept.first.y(), kept.first.x() - 1, kept.last.y());                     // left
  add(kept.last.x() + 1, kept.first.y(), width - 1, kept.last.y());              // right
  return out;
}

Grid2D coveringPoints(const Grid2D& grid, const std::vector<Eigen::Vector2d>& points, double margin,
                      long long max_cells) {
  Eigen::AlignedBox2d extent(grid.origin, grid.maxCorner());
  const Eigen::AlignedBox2d before = extent;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    extent.extend(p - Eigen::Vector2d::Constant(margin));
    extent.extend(p + Eigen::Vector2d::Constant(margin));
  }
  if (extent.isApprox(before)) return grid;
  // Snap outwards to whole cells of the grid, so its origin shifts by whole cells.
  const Eigen::Vector2d lo = grid.origin + grid.resolution * ((extent.min() - grid.origin) / grid.resolution).array().floor().matrix();
  const Eigen::Vector2d hi = grid.origin + grid.resolution * ((extent.max() - grid.origin) / grid.resolution).array().ceil().matrix();
  const Eigen::Vector2d cells = ((hi - lo) / grid.resolution).array().round();
  if (cells.x() * cells.y() > static_cast<double>(max_cells)) return grid;
  return reframed(grid, Eigen::AlignedBox2d(lo, hi), Grid2D::kUnknown);
}

}  // namespace wheelchair_nav
