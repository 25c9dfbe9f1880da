#pragma once
// A goal path (nav_msgs/Path) as the controller's waypoints in its pose frame.
#include <nav_msgs/Path.h>
#include <tf2_ros/buffer.h>

#include <string>
#include <vector>

#include "wheelchair_nav/control/rotate_translate_controller.hpp"

namespace wheelchair_nav {

/// The path's positions in `pose_frame` (the path's frame; empty: already `pose_frame`), the last
/// one with the goal heading unless its quaternion is all zeros ("any heading"); a goal
/// orientation that is not finite or cannot be normalised is refused. Waits up to
/// `transform_timeout` s for the transform. Throws (tf2::TransformException, std::runtime_error
/// for a non-finite waypoint or goal orientation) with a message that says why the goal is refused.
std::vector<Waypoint> waypointsInFrame(const nav_msgs::Path& path, const std::string& pose_frame,
                                       const tf2_ros::Buffer& buffer, double transform_timeout);

}  // namespace wheelchair_nav
