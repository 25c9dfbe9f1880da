#pragma once
// Grid2D <-> nav_msgs/OccupancyGrid (same cell values and row order).
#include <nav_msgs/OccupancyGrid.h>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/mapping/grid_map_files.hpp"

namespace wheelchair_nav {

inline nav_msgs::OccupancyGrid toOccupancyGridMsg(const Grid2D& grid, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(grid.resolution);
  msg.info.width = static_cast<uint32_t>(grid.width);
  msg.info.height = static_cast<uint32_t>(grid.height);
  msg.info.origin.position.x = grid.origin.x();
  msg.info.origin.position.y = grid.origin.y();
  msg.info.origin.orientation.w = 1.0;
  msg.data = grid.cells;
  return msg;
}

/// Throws std::invalid_argument for a rotated origin or a data size that does not match.
inline Grid2D fromOccupancyGridMsg(const nav_msgs::OccupancyGrid& msg) {
  const auto& q = msg.info.origin.orientation;
  if (std::abs(q.x) + std::abs(q.y) + std::abs(q.z) > 1e-9)
    throw std::invalid_argument("occupancy grid: a rotated origin is not supported");
  if (msg.data.size() != static_cast<size_t>(msg.info.width) * msg.info.height || msg.info.resolution <= 0.0f)
    throw std::invalid_argument("occupancy grid: data size or resolution is inconsistent");
  Grid2D grid(static_cast<int>(msg.info.width), static_cast<int>(msg.info.height), msg.info.resolution,
              Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y));
  grid.cells = msg.data;
  return grid;
}

}  // namespace wheelchair_nav
