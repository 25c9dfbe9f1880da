#pragma once
// Headings for the poses of a planned path: each pose faces the next one, so that a client
// drawing or following the path (rviz's arrows, a local planner) sees where the chair will go,
// and the last one faces the goal's heading.
#include <Eigen/Core>
#include <vector>

namespace wheelchair_nav {

/// The yaw [rad] of each waypoint: pose i faces waypoint i + 1; a waypoint repeated (a
/// zero-length segment) keeps the heading of the segment before it (the first ones: of the
/// first real segment). The last pose gets `final_yaw` when it is finite, else the heading the
/// path arrives with. Without any real segment (one waypoint, or all equal) every pose gets
/// `final_yaw`, else `start_yaw` (the chair's heading: it need not turn), else 0. Empty in,
/// empty out.
std::vector<double> pathHeadings(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw);

}  // namespace wheelchair_nav
