#pragma once
// Grows obstacles by the chair's footprint radius plus a safety margin, so that planners can
// treat the chair as a point: a cell is blocked when its centre is within the radius of an
// obstacle cell's centre.
#include <string>

#include "wheelchair_nav/mapping/grid2d.hpp"

namespace wheelchair_nav {

struct GridInflationConfig {
  double inflation_radius = 0.45;  ///< m, footprint radius + safety margin; 0 copies the grid
  int occupied_threshold = 50;     ///< values >= this are the obstacles that get inflated
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

class GridInflator {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit GridInflator(GridInflationConfig config);

  /// Every cell whose centre lies within inflation_radius (inclusive, in metres between
  /// centres) of an obstacle cell becomes Grid2D::kOccupied; the others, unknown ones
  /// included, keep their value. One exact distance transform: O(cells), any radius.
  Grid2D inflate(const Grid2D& grid) const;

  const GridInflationConfig& config() const { return config_; }

 private:
  GridInflationConfig config_;
};

}  // namespace wheelchair_nav
