#pragma once
// Which grid values a planner may drive through: the one rule shared by A*, the OMPL
// validity checker and the path checks, so that they never disagree about a cell.
#include <cstdint>
#include <string>

#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

struct CellTraversability {
  /// Values >= this are obstacles (OccupancyGrid convention: 100 occupied, 0 free).
  int occupied_threshold = 50;
  /// Unknown (-1) cells: true drives through them (a Kinect leaves much of a room unseen,
  /// e.g. behind the chair), false treats them as obstacles.
  bool unknown_is_free = true;

  /// Empty when valid, else "name: why".
  std::string validate() const;

  bool isFree(int8_t value) const {
    if (value < 0) return unknown_is_free;
    return value < occupied_threshold;
  }
  /// Off-map cells are never free.
  bool isFree(const Grid2D& grid, const Eigen::Vector2i& cell) const {
    return grid.inBounds(cell) && isFree(grid.at(cell));
  }
  bool isFree(const Grid2D& grid, const Eigen::Vector2d& point) const { return isFree(grid, grid.cellOf(point)); }
};

}  // namespace wheelchair_nav
