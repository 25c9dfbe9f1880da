#pragma once
// main() of the experiment drivers (src/nodes/): plain nodes that run one experiment and exit
// with its status, so that a launch file with the node `required` ends when it does.
#include <ros/ros.h>

#include <exception>

namespace wheelchair_nav {

/// ros::init, an AsyncSpinner of `spinner_threads` for the driver's callbacks, then
/// Driver().run()'s status; 2 when the driver throws (its constructor refuses a parameter,
/// after a ROS_FATAL naming it).
template <typename Driver>
int runDriverNode(int argc, char** argv, const char* name, unsigned spinner_threads) {
  ros::init(argc, argv, name);
  ros::AsyncSpinner spinner(spinner_threads);
  spinner.start();
  try {
    Driver driver;
    const int code = driver.run();
    ros::shutdown();
    return code;
  } catch (const std::exception&) {
    return 2;
  }
}

}  // namespace wheelchair_nav
