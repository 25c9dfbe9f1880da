#pragma once
// The inflated grid the planner rostests publish themselves, so that the planner's answers
// are judged alone (no mapping in the loop).
#include <nav_msgs/OccupancyGrid.h>

#include <string>

namespace wheelchair_nav {
namespace testing_utils {

/// 8 x 8 m at 5 cm around the start, in `frame`: a 2 m wall at x = 1.5 (y in [-1, 1]) in
/// front of the chair, and a closed 1 x 1 m box of walls around (3, 3).
inline nav_msgs::OccupancyGrid plannerTestGrid(const std::string& frame = "odom") {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame;
  g.info.resolution = 0.05f;
  g.info.width = g.info.height = 160;
  g.info.origin.position.x = g.info.origin.position.y = -4.0;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(160 * 160, 0);
  const auto mark = [&](double x0, double y0, double x1, double y1) {
    for (double x = x0; x <= x1 + 1e-9; x += 0.025)
      for (double y = y0; y <= y1 + 1e-9; y += 0.025)
        g.data[static_cast<int>((y + 4.0) / 0.05) * 160 + static_cast<int>((x + 4.0) / 0.05)] = 100;
  };
  mark(1.4, -1.0, 1.6, 1.0);                                          // the wall ahead
  mark(2.4, 2.4, 3.6, 2.5), mark(2.4, 3.5, 3.6, 3.6);                 // the box: bottom, top
  mark(2.4, 2.4, 2.5, 3.6), mark(3.5, 2.4, 3.6, 3.6);                 // left, right
  return g;
}

}  // namespace testing_utils
}  // namespace wheelchair_nav
