#include "wheelchair_nav/mapping/grid_inflator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/mapping/grid_distance_transform.hpp"

namespace wheelchair_nav {

std::string GridInflationConfig::validate() const {
  std::ostringstream why;
  if (!(inflation_radius >= 0.0 && std::isfinite(inflation_radius)))
    why << "inflation_radius: must be >= 0 and finite, got " << inflation_radius;
  else if (occupied_threshold < 1 || occupied_threshold > 100)
    why << "occupied_threshold: must be in [1, 100], got " << occupied_threshold;
  return why.str();
}

GridInflator::GridInflator(GridInflationConfig config) : config_(config) {
  const std::string why = config_.validate();
  if (!why.empty()) throw std::invalid_argument("GridInflationConfig: " + why);
}

Grid2D GridInflator::inflate(const Grid2D& grid) const {
  Grid2D inflated = grid;
  if (config_.inflation_radius <= 0.0 || grid.size() == 0) return inflated;
  const std::vector<double> d2 = squaredCellDistanceToObstacles(grid, config_.occupied_threshold);
  // Squared distances between centres are integers: the tolerance only keeps a radius of
  // exactly k cells from losing the k-th cell to rounding of radius / resolution.
  const double radius_cells = config_.inflation_radius / grid.resolution;
  const double limit = radius_cells * radius_cells * (1.0 + 1e-9) + 1e-9;
  for (size_t i = 0; i < d2.size(); ++i)
    if (d2[i] <= limit) inflated.cells[i] = Grid2D::kOccupied;
  return inflated;
}

}  // namespace wheelchair_nav
