#pragma once
// The obstacle mapper's parameter names (config/obstacle_mapper.yaml), shared by the nodelet
// and the offline tools (bench map).
#include <Eigen/Core>
#include <limits>
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/mapping/grid_extent.hpp"
#include "wheelchair_nav/mapping/obstacle_mapper.hpp"
#include "wheelchair_nav/mapping/octomap_grid_projector.hpp"

namespace wheelchair_nav {

/// The obstacle mapper nodelet's settings: the OctoMap's, the grid's, the node's own.
struct ObstacleMapperNodeConfig {
  // What the chair runs, where it differs from the projection's library default.
  ObstacleMapperNodeConfig() { projection.inflation_radius = 0.55; }  // m: footprint radius (0.45) + margin (0.10)
  ObstacleMapperConfig mapper;
  GridProjectionConfig projection;
  GridExtentConfig extent;
  Eigen::Vector2d map_min{-6.0, -6.0}, map_max{6.0, 6.0};  // the grid's start extent in the map frame [m]
  std::string map_file;            // an OctoMap (.bt) to start from; empty: an empty map
  int stride = 2;                  // every stride-th pixel of every stride-th row of the organised cloud
  std::string map_frame = "map";
  int tf_queue_size = 5;           // clouds waiting for map -> cloud frame to cover their stamp
  double future_stamp_tolerance = 0.5;  // s: clouds stamped further ahead of the clock are refused
  double publish_period = 0.5;     // s between grid publications (rviz, the planner)
  std::string save_prefix = "/tmp/wheelchair_nav_map";
};

/// `Params` as for readIcpConfig().
template <typename Params>
ObstacleMapperNodeConfig readObstacleMapperNodeConfig(const Params& p) {
  ObstacleMapperNodeConfig c;
  ObstacleMapperConfig& m = c.mapper;
  m.resolution = p.positive("resolution", m.resolution);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, m, max_range, prob_hit, prob_miss, discretize);
  p.require(m.validate());
  GridProjectionConfig& g = c.projection;
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, g, height_min, height_max, inflation_radius);
  g.resolution = m.resolution;
  p.require(g.validate());
  c.map_min = {p.get("map_min_x", c.map_min.x()), p.get("map_min_y", c.map_min.y())};
  c.map_max = {p.get("map_max_x", c.map_max.x()), p.get("map_max_y", c.map_max.y())};
  if (!(c.map_max.array() > c.map_min.array()).all()) p.fail("map_max_x", "the map extent must have max > min");
  GridExtentConfig& e = c.extent;
  const std::string mode = p.template get<std::string>("grid_mode", toString(e.mode));
  if (!parseGridMode(mode, &e.mode)) p.fail("grid_mode", "must be 'bounds' or 'rolling', got '" + mode + "'");
  e.resolution = m.resolution;
  e.chunk = p.positive("grid_chunk", e.chunk);
  e.rolling_window_size = p.positive("rolling_window_size", e.rolling_window_size);
  e.max_cells = p.get("max_grid_cells", static_cast<int>(e.max_cells));
  p.require(e.validate());
  const GridExtentPolicy policy(e);
  if (policy.cellsOf(Eigen::AlignedBox2d(c.map_min, c.map_max)) > e.max_cells)
    p.fail("max_grid_cells", "the start extent (map_min_*, map_max_*) alone needs more cells");
  c.map_file = p.get("map_file", c.map_file);
  c.stride = p.intInRange("stride", c.stride, 1, std::numeric_limits<int>::max());
  c.map_frame = p.nonEmpty("map_frame", c.map_frame);
  c.tf_queue_size = p.intInRange("tf_queue_size", c.tf_queue_size, 1, std::numeric_limits<int>::max());
  c.publish_period = p.positive("publish_period", c.publish_period);
  c.save_prefix = p.nonEmpty("save_prefix", c.save_prefix);
  c.future_stamp_tolerance = p.nonNegative("future_stamp_tolerance", c.future_stamp_tolerance);
  return c;
}

}  // namespace wheelchair_nav
