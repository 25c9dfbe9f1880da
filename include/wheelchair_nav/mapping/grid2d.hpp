#pragma once
// A raw 2-D occupancy grid, laid out like nav_msgs/OccupancyGrid (row-major, cell (0, 0) at
// `origin`, x along columns, y along rows), so that the ROS wrapper copies it field by field.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace wheelchair_nav {

struct Grid2D {
  static constexpr int8_t kUnknown = -1;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;

  int width = 0;              ///< cells along x
  int height = 0;             ///< cells along y
  double resolution = 0.05;   ///< m per cell side
  Eigen::Vector2d origin{0.0, 0.0};  ///< world position of cell (0, 0)'s lower-left corner
  std::vector<int8_t> cells;  ///< width * height values: -1 unknown, 0 free, 100 occupied (1..99 allowed)

  Grid2D() = default;
  /// Throws std::invalid_argument naming the bad parameter (non-positive size or
  /// resolution, non-finite origin).
  Grid2D(int width, int height, double resolution, const Eigen::Vector2d& origin, int8_t fill = kUnknown);

  /// The smallest grid covering [min, max] whose origin is a multiple of `resolution`, so that
  /// its cells line up with an octree (or another grid) of the same resolution.
  static Grid2D covering(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double resolution,
                         int8_t fill = kUnknown);

  size_t size() const { return cells.size(); }
  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool inBounds(const Eigen::Vector2i& cell) const { return inBounds(cell.x(), cell.y()); }
  /// Whether the world point lies on the grid.
  bool contains(const Eigen::Vector2d& point) const { return inBounds(cellOf(point)); }

  /// The cell containing a world point (may be out of bounds; points on a shared border
  /// belong to the upper/right cell).
  Eigen::Vector2i cellOf(const Eigen::Vector2d& point) const;
  /// World position of a cell's centre.
  Eigen::Vector2d cellCenter(const Eigen::Vector2i& cell) const {
    return origin + resolution * (cell.cast<double>() + Eigen::Vector2d::Constant(0.5));
  }
  Eigen::Vector2d cellCenter(int index) const { return cellCenter(cellOfIndex(index)); }

  int index(int x, int y) const { return y * width + x; }
  int index(const Eigen::Vector2i& cell) const { return index(cell.x(), cell.y()); }
  Eigen::Vector2i cellOfIndex(int index) const { return {index % width, index / width}; }

  int8_t at(const Eigen::Vector2i& cell) const { return cells[static_cast<size_t>(index(cell))]; }
  int8_t& at(const Eigen::Vector2i& cell) { return cells[static_cast<size_t>(index(cell))]; }

  /// World extent: origin and origin + (width, height) * resolution.
  Eigen::Vector2d maxCorner() const { return origin + resolution * Eigen::Vector2d(width, height); }
};

}  // namespace wheelchair_nav
