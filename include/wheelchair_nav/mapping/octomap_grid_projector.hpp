#pragma once
// 3-D occupancy (OctoMap) -> the 2-D grid the planners use (paper V-C: "create a 2D-map of
// the environment"): only the height band the chair and its user sweep counts, so that the
// floor and overhanging things above the user's head are not obstacles.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_inflator.hpp"

namespace octomap {
class OcTree;
}

namespace wheelchair_nav {

struct GridProjectionConfig {
  /// Band of map-frame z [m] the chair occupies. Voxels overlapping (height_min, height_max)
  /// count; height_min above the floor (plus its noise and one voxel) keeps the floor out.
  double height_min = 0.10;
  double height_max = 1.50;
  double resolution = 0.05;  ///< m per grid cell; equal to the octree's for one voxel per cell
  /// Footprint radius + safety margin [m]: obstacles are grown by it in the inflated grid.
  double inflation_radius = 0.45;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

/// Both grids of one projection: `occupancy` is what was seen, for display and clearance;
/// `inflated` is what a point-sized planner must avoid.
struct ProjectedGrids {
  Grid2D occupancy;
  Grid2D inflated;
};

class OctomapGridProjector {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit OctomapGridProjector(GridProjectionConfig config);

  /// Grid covering [min, max] (origin snapped down to a multiple of the resolution, see
  /// Grid2D::covering). A cell is
  ///   occupied (100) if any occupied octree leaf overlapping the band covers part of it,
  ///   free (0) if no occupied but at least one free (observed) leaf in the band covers it,
  ///   unknown (-1) otherwise (nothing in the band observed there).
  /// Free space below the band (e.g. rays that only cleared air near the floor) does not
  /// make a cell free: what the chair's body would hit was never seen.
  ProjectedGrids project(const octomap::OcTree& tree, const Eigen::Vector2d& min, const Eigen::Vector2d& max) const;

  /// The occupancy grid alone (no inflation).
  Grid2D projectOccupancy(const octomap::OcTree& tree, const Eigen::Vector2d& min, const Eigen::Vector2d& max) const;

  /// After an insertion that changed the tree only within [min, max] (x, y; e.g.
  /// ObstacleMapper::lastUpdateBounds()): re-projects the cells overlapping that area, the
  /// same as a full project() there, and re-inflates around it (bit-identical to inflating
  /// the whole grid). `grids` must come from project() or reframe().
  void update(const octomap::OcTree& tree, ProjectedGrids& grids, const Eigen::Vector2d& min,
              const Eigen::Vector2d& max) const;

  /// Moves `grids` to `extent` (a growing or rolling map; see reframed(): the origins must
  /// differ by whole cells): cells both extents cover keep their values, the new ones are
  /// projected from the tree, and the whole is re-inflated. The same as project() over extent.
  void reframe(const octomap::OcTree& tree, ProjectedGrids& grids, const Eigen::AlignedBox2d& extent) const;

  const GridProjectionConfig& config() const { return config_; }

 private:
  /// Re-projects cells first..last (inclusive, on the grid) from scratch.
  void projectCells(const octomap::OcTree& tree, Grid2D& grid, const Eigen::Vector2i& first,
                    const Eigen::Vector2i& last) const;
  /// Re-inflates the cells that occupancy cells first..last can affect (within the radius).
  void reinflateAround(ProjectedGrids& grids, const Eigen::Vector2i& first, const Eigen::Vector2i& last) const;

  GridProjectionConfig config_;
  GridInflator inflator_;
};

}  // namespace wheelchair_nav
