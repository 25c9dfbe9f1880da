#pragma once
// Small helpers shared by the rostest nodes.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>
#include <mutex>

#include "wheelchair_nav/TrajectoryEvaluation.h"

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

/// The evaluator's latched result for `estimate`, or null if none arrived in time.
inline TrajectoryEvaluation::ConstPtr waitForEvaluation(ros::NodeHandle& nh, const std::string& estimate,
                                                        double sim_seconds) {
  std::mutex mutex;
  TrajectoryEvaluation::ConstPtr result;
  ros::Subscriber sub = nh.subscribe<TrajectoryEvaluation>(
      "evaluation/" + estimate, 1, [&](const TrajectoryEvaluation::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        result = m;
      });
  waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return result != nullptr;
  }, sim_seconds);
  std::lock_guard<std::mutex> lock(mutex);
  return result;
}

/// main() of a rostest node: gtest + ROS with a background spinner for the callbacks.
inline int runRosTests(int argc, char** argv, const char* node_name, int spinner_threads) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::AsyncSpinner spinner(spinner_threads);
  spinner.start();
  return RUN_ALL_TESTS();
}

}  // namespace testing_utils
}  // namespace wheelchair_nav
