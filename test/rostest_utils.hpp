#pragma once
// Small helpers shared by the rostest nodes.
#include <ros/ros.h>

#include <functional>

namespace wheelchair_nav {
namespace testing_utils {

/// Spins until `done()` or until `sim_seconds` of ROS time (sim time under the simulator)
/// or `wall_seconds` of wall time have passed; returns done().
inline bool waitFor(const std::function<bool()>& done, double sim_seconds, double wall_seconds = 600.0) {
  const ros::WallTime wall_deadline = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (!ros::Time::isValid() || ros::Time::now().isZero()) {
    if (ros::WallTime::now() > wall_deadline || !ros::ok()) return false;
    ros::WallDuration(0.01).sleep();
  }
  const ros::Time sim_deadline = ros::Time::now() + ros::Duration(sim_seconds);
  while (ros::ok() && !done()) {
    if (ros::Time::now() > sim_deadline || ros::WallTime::now() > wall_deadline) return done();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

}  // namespace testing_utils
}  // namespace wheelchair_nav
