#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"

#include "wheelchair_nav/mapping/grid_reframe.hpp"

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
  projectCells(tree, grid, Eigen::Vector2i(0, 0), Eigen::Vector2i(grid.width - 1, grid.height - 1));
  return grid;
}

void OctomapGridProjector::projectCells(const octomap::OcTree& tree, Grid2D& grid, const Eigen::Vector2i& first,
                                        const Eigen::Vector2i& last) const {
  for (int cy = first.y(); cy <= last.y(); ++cy)
    std::fill_n(grid.cells.begin() + grid.index(first.x(), cy), last.x() - first.x() + 1, Grid2D::kUnknown);
  if (tree.size() == 0) return;

  // Keys of the voxels overlapping the cells' area and the open height band.
  const double res = tree.getResolution();
  const Eigen::Vector2d area_min = grid.origin + grid.resolution * first.cast<double>();
  const Eigen::Vector2d area_max = grid.origin + grid.resolution * (last + Eigen::Vector2i(1, 1)).cast<double>();
  const auto kx = overlappingKeys(area_min.x(), area_max.x(), res);
  const auto ky = overlappingKeys(area_min.y(), area_max.y(), res);
  const auto kz = overlappingKeys(config_.height_min, config_.height_max, res);
  if (kz.second < kz.first) return;  // a band thinner than the border tolerance
  const octomap::OcTreeKey min_key(kx.first, ky.first, kz.first);
  const octomap::OcTreeKey max_key(kx.second, ky.second, kz.second);

  const auto mark = [&](bool occupied, int x0, int x1, int y0, int y1) {
    x0 = std::max(x0, first.x());
    x1 = std::min(x1, last.x());
    y0 = std::max(y0, first.y());
    y1 = std::min(y1, last.y());
    for (int cy = y0; cy <= y1; ++cy) {
      int8_t* row = grid.cells.data() + static_cast<size_t>(cy) * grid.width;
      for (int cx = x0; cx <= x1; ++cx) {
        if (occupied) row[cx] = Grid2D::kOccupied;
        else if (row[cx] == Grid2D::kUnknown) row[cx] = Grid2D::kFree;
      }
    }
  };

  // Fast path, the usual case: cells are the octree's voxel columns, so a leaf's cells follow
  // from its key by integer arithmetic.
  const Eigen::Vector2d origin_voxels = grid.origin / res;
  const bool aligned = std::abs(grid.resolution - res) <= 1e-9 * res &&
                       (origin_voxels - origin_voxels.array().round().matrix()).cwiseAbs().maxCoeff() < 1e-6;
  const int key_of_cell0_x = static_cast<int>(std::lround(origin_voxels.x())) + 32768;
  const int key_of_cell0_y = static_cast<int>(std::lround(origin_voxels.y())) + 32768;
  const unsigned tree_depth = tree.getTreeDepth();

  const double inv_res = 1.0 / grid.resolution;
  for (auto it = tree.begin_leafs_bbx(min_key, max_key), end = tree.end_leafs_bbx(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    if (aligned) {
      // A leaf at depth d spans 2^(16 - d) voxels per axis; its key is the first voxel of its
      // upper half (the voxel itself at full depth).
      const int size = 1 << (tree_depth - it.getDepth());
      const octomap::OcTreeKey key = it.getKey();
      const int x0 = key[0] - size / 2 - key_of_cell0_x, y0 = key[1] - size / 2 - key_of_cell0_y;
      mark(occupied, x0, x0 + size - 1, y0, y0 + size - 1);
      continue;
    }
    // General case: cells overlapped by the leaf's footprint.
    const double half = 0.5 * it.getSize();
    const double x = it.getX(), y = it.getY();
    mark(occupied, static_cast<int>(std::floor((x - half - grid.origin.x()) * inv_res + kBorderTolerance)),
         static_cast<int>(std::ceil((x + half - grid.origin.x()) * inv_res - kBorderTolerance)) - 1,
         static_cast<int>(std::floor((y - half - grid.origin.y()) * inv_res + kBorderTolerance)),
         static_cast<int>(std::ceil((y + half - grid.origin.y()) * inv_res - kBorderTolerance)) - 1);
  }
}

void OctomapGridProjector::update(const octomap::OcTree& tree, ProjectedGrids& grids, const Eigen::Vector2d& min,
                                  const Eigen::Vector2d& max) const {
  Grid2D& grid = grids.occupancy;
  if (grid.size() == 0 || std::abs(grid.resolution - config_.resolution) > 1e-12)
    throw std::invalid_argument("OctomapGridProjector::update: grids were not made by this projector");
  const Eigen::Vector2i first = grid.cellOf(min).cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i last = grid.cellOf(max).cwiseMin(Eigen::Vector2i(grid.width - 1, grid.height - 1));
  if ((first.array() <= last.array()).all()) {
    projectCells(tree, grid, first, last);
    reinflateAround(grids, first, last);
  }
}

void OctomapGridProjector::reinflateAround(ProjectedGrids& grids, const Eigen::Vector2i& first,
                                           const Eigen::Vector2i& last) const {
  const Grid2D& occupancy = grids.occupancy;
  const Eigen::Vector2i grid_last(occupancy.width - 1, occupancy.height - 1);
  // An inflated cell depends on the occupancy within the radius: the cells within it of the
  // changed ones may change, and they depend on the cells within it again.
  const int reach = static_cast<int>(std::ceil(config_.inflation_radius / occupancy.resolution)) + 1;
  const Eigen::Vector2i paste_first = (first.array() - reach).matrix().cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i paste_last = (last.array() + reach).matrix().cwiseMin(grid_last);
  const Eigen::Vector2i crop_first = (first.array() - 2 * reach).matrix().cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i crop_last = (last.array() + 2 * reach).matrix().cwiseMin(grid_last);
  const bool whole = crop_first == Eigen::Vector2i(0, 0) && crop_last == grid_last;
  if (whole || grids.inflated.width != occupancy.width || grids.inflated.height != occupancy.height ||
      grids.inflated.origin != occupancy.origin) {
    grids.inflated = inflator_.inflate(occupancy);
    return;
  }
  const Eigen::Vector2d crop_min = occupancy.origin + occupancy.resolution * crop_first.cast<double>();
  const Eigen::Vector2d crop_max = occupancy.origin + occupancy.resolution * (crop_last + Eigen::Vector2i(1, 1)).cast<double>();
  const Grid2D crop = inflator_.inflate(reframed(occupancy, Eigen::AlignedBox2d(crop_min, crop_max)));
  const int row_cells = paste_last.x() - paste_first.x() + 1;
  for (int y = paste_first.y(); y <= paste_last.y(); ++y) {
    const auto from = crop.cells.begin() + crop.index(paste_first.x() - crop_first.x(), y - crop_first.y());
    std::copy_n(from, row_cells, grids.inflated.cells.begin() + grids.inflated.index(paste_first.x(), y));
  }
}

void OctomapGridProjector::reframe(const octomap::OcTree& tree, ProjectedGrids& grids,
                                   const Eigen::AlignedBox2d& extent) const {
  if (grids.occupancy.size() == 0 || std::abs(grids.occupancy.resolution - config_.resolution) > 1e-12)
    throw std::invalid_argument("OctomapGridProjector::reframe: grids were not made by this projector");
  CellRange kept;
  grids.occupancy = reframed(grids.occupancy, extent, Grid2D::kUnknown, &kept);
  for (const CellRange& r : cellsOutside(grids.occupancy.width, grids.occupancy.height, kept))
    projectCells(tree, grids.occupancy, r.first, r.last);
  grids.inflated = inflator_.inflate(grids.occupancy);
}

ProjectedGrids OctomapGridProjector::project(const octomap::OcTree& tree, const Eigen::Vector2d& min,
                                             const Eigen::Vector2d& max) const {
  ProjectedGrids grids;
  grids.occupancy = projectOccupancy(tree, min, max);
  grids.inflated = inflator_.inflate(grids.occupancy);
  return grids;
}

}  // namespace wheelchair_nav
