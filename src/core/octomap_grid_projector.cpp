#include "wheelchair_nav/core/octomap_grid_projector.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wheelchair_nav {

namespace {

/// A few ulps of a cell: leaf borders that coincide with cell borders must not spill over.
constexpr double kBorderTolerance = 1e-6;

/// Key range [first, last] of the voxels overlapping the open interval (lo, hi) along one
/// axis, clamped to the tree's 16-bit key range (voxel k spans [k - 32768, k - 32767) * res).
std::pair<octomap::key_type, octomap::key_type> overlappingKeys(double lo, double hi, double resolution) {
  const double first = std::floor(lo / resolution + kBorderTolerance) + 32768.0;
  const double last = std::ceil(hi / resolution - kBorderTolerance) - 1.0 + 32768.0;
  return {static_cast<octomap::key_type>(std::clamp(first, 0.0, 65535.0)),
          static_cast<octomap::key_type>(std::clamp(last, 0.0, 65535.0))};
}

GridInflationConfig inflationOf(const GridProjectionConfig& config) {
  const std::string why = config.validate();
  if (!why.empty()) throw std::invalid_argument("GridProjectionConfig: " + why);
  GridInflationConfig inflation;
  inflation.inflation_radius = config.inflation_radius;
  return inflation;
}

}  // namespace

std::string GridProjectionConfig::validate() const {
  std::ostringstream why;
  if (!std::isfinite(height_min)) why << "height_min: must be finite, got " << height_min;
  else if (!(height_max > height_min && std::isfinite(height_max)))
    why << "height_max: must be finite and > height_min, got " << height_max;
  else if (!(resolution > 0.0 && std::isfinite(resolution))) why << "resolution: must be > 0, got " << resolution;
  else if (!(inflation_radius >= 0.0 && std::isfinite(inflation_radius)))
    why << "inflation_radius: must be >= 0 and finite, got " << inflation_radius;
  return why.str();
}

OctomapGridProjector::OctomapGridProjector(GridProjectionConfig config)
    : config_(config), inflator_(inflationOf(config)) {}

Grid2D OctomapGridProjector::projectOccupancy(const octomap::OcTree& tree, const Eigen::Vector2d& min,
                                              const Eigen::Vector2d& max) const {
  Grid2D grid = Grid2D::covering(min, max, config_.resolution, Grid2D::kUnknown);
  if (tree.size() == 0) return grid;

  // Keys of the voxels overlapping the grid's area and the open height band.
  const double res = tree.getResolution();
  const Eigen::Vector2d grid_max = grid.maxCorner();
  const auto kx = overlappingKeys(grid.origin.x(), grid_max.x(), res);
  const auto ky = overlappingKeys(grid.origin.y(), grid_max.y(), res);
  const auto kz = overlappingKeys(config_.height_min, config_.height_max, res);
  if (kz.second < kz.first) return grid;  // a band thinner than the border tolerance
  const octomap::OcTreeKey min_key(kx.first, ky.first, kz.first);
  const octomap::OcTreeKey max_key(kx.second, ky.second, kz.second);

  const double inv_res = 1.0 / grid.resolution;
  for (auto it = tree.begin_leafs_bbx(min_key, max_key), end = tree.end_leafs_bbx(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    // Cells overlapped by the leaf's footprint (leaves of a pruned tree span several voxels).
    const double half = 0.5 * it.getSize();
    const double x = it.getX(), y = it.getY();
    const int x0 = std::max(0, static_cast<int>(std::floor((x - half - grid.origin.x()) * inv_res + kBorderTolerance)));
    const int x1 = std::min(grid.width - 1,
                            static_cast<int>(std::ceil((x + half - grid.origin.x()) * inv_res - kBorderTolerance)) - 1);
    const int y0 = std::max(0, static_cast<int>(std::floor((y - half - grid.origin.y()) * inv_res + kBorderTolerance)));
    const int y1 = std::min(grid.height - 1,
                            static_cast<int>(std::ceil((y + half - grid.origin.y()) * inv_res - kBorderTolerance)) - 1);
    for (int cy = y0; cy <= y1; ++cy) {
      int8_t* row = grid.cells.data() + static_cast<size_t>(cy) * grid.width;
      for (int cx = x0; cx <= x1; ++cx) {
        if (occupied) row[cx] = Grid2D::kOccupied;
        else if (row[cx] == Grid2D::kUnknown) row[cx] = Grid2D::kFree;
      }
    }
  }
  return grid;
}

ProjectedGrids OctomapGridProjector::project(const octomap::OcTree& tree, const Eigen::Vector2d& min,
                                             const Eigen::Vector2d& max) const {
  ProjectedGrids grids;
  grids.occupancy = projectOccupancy(tree, min, max);
  grids.inflated = inflator_.inflate(grids.occupancy);
  return grids;
}

}  // namespace wheelchair_nav
