// Obstacle stop: waypoints straight through the round obstacle of worlds/paper_avoidance.yaml
// (r = 0.25 m at (-1.25, 1.25)); the chair (footprint r = 0.45 m) must stop short of it by the
// motion-capture truth, say why, stay stopped, and move again on a new goal. And a blind
// obstacle camera (no return anywhere: all-NaN clouds) is no view: forward motion stops within
// the obstacle timeout, and goes on when the camera sees again.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <Eigen/Core>
#include <cmath>
#include <mutex>

#include "drive_fixture.hpp"
#include "rostest_utils.hpp"

namespace wheelchair_nav {

TEST(ObstacleStop, StopsBeforeContactHoldsAndGoesOnWithANewGoal) {
  ros::NodeHandle nh;
  std::mutex mutex;
  nav_msgs::Odometry truth;
  ControllerState state;
  bool have_truth = false;
  double min_gap = INFINITY;  // footprint to the obstacle's surface [m]
  const double obstacle_x = -1.25, obstacle_y = 1.25, obstacle_r = 0.25, footprint_r = 0.45;
  ros::Subscriber truth_sub = nh.subscribe<nav_msgs::Odometry>("ground_truth", 50, [&](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    truth = *m;
    have_truth = true;
    const double d = std::hypot(m->pose.pose.position.x - obstacle_x, m->pose.pose.position.y - obstacle_y);
    min_gap = std::min(min_gap, d - obstacle_r - footprint_r);
  });
  ros::Subscriber state_sub = nh.subscribe<ControllerState>("controller_state", 10, [&](const ControllerState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    state = *m;
  });
  ros::Publisher goal_pub = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  ASSERT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return have_truth && !state.pose_stale && goal_pub.getNumSubscribers() > 0;
  }, 60.0));
  testing_utils::waitFor([] { return false; }, 1.0);  // the obstacle camera's first clouds

  const auto send = [&](double x, double y) { goal_pub.publish(testing_utils::waypointPath(x, y)); };
  const auto speed = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return std::abs(truth.twist.twist.linear.x) + std::abs(truth.twist.twist.angular.z);
  };
  const auto position = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return Eigen::Vector2d(truth.pose.pose.position.x, truth.pose.pose.position.y);
  };

  send(-2.5, 2.5);  // through the obstacle
  ASSERT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return state.reason.rfind("obstacle", 0) == 0;
  }, 40.0)) << "the controller never stopped for the obstacle; reason '" << state.reason << "'";
  testing_utils::waitFor([] { return false; }, 3.0);  // braking, then holding
  EXPECT_LT(speed(), 0.01) << "the chair did not stop";
  const Eigen::Vector2d stopped_at = position();
  EXPECT_GT(stopped_at.norm(), 0.3) << "the chair should have driven towards the obstacle first";
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_GT(min_gap, 0.05) << "the footprint came within " << min_gap << " m of the obstacle";
    EXPECT_EQ(state.phase, "stopped");
    std::cout << "stopped " << min_gap << " m short of the obstacle; " << state.reason << "\n";
  }
  testing_utils::waitFor([] { return false; }, 3.0);
  EXPECT_LT((position() - stopped_at).norm(), 0.01) << "the stop did not hold";

  send(0.0, 0.0);  // a new goal, away from it
  EXPECT_TRUE(testing_utils::waitFor([&] { return (position() - stopped_at).norm() > 0.2; }, 40.0))
      << "the chair did not go on with a new goal";
}

// Runs after the test above: the chair is on its way back to (0, 0).
TEST(ObstacleStop, ABlindObstacleCameraStopsForwardMotion) {
  ros::NodeHandle nh;
  testing_utils::DriveWatch watch(nh);
  ros::ServiceClient blind = nh.serviceClient<std_srvs::SetBool>("simulator/set_depth_dropout");
  ASSERT_TRUE(blind.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.heard() && watch.state.last().phase == "done"; }, 60.0))
      << "the chair did not reach (0, 0); controller: " << watch.controller();
  watch.sendGoal(1.2);  // 1.2 m towards +x: free (the wall 0.85 m beyond the footprint)
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.truth.last().twist.twist.linear.x > 0.15; }, 30.0))
      << "the chair never got going; controller: " << watch.controller();

  // both Kinects: no return anywhere (a covered lens)
  ASSERT_TRUE(testing_utils::setFault(blind, true));
  // obstacle_timeout (0.5 s) + the chair's lag and deceleration from 0.3 m/s (< 1 s).
  EXPECT_TRUE(testing_utils::waitFor([&] { return watch.speed() < 0.01; }, 2.0))
      << "still moving 2 s after the obstacle camera went blind; controller: " << watch.controller();
  EXPECT_EQ(watch.state.last().phase, "stopped");
  EXPECT_EQ(watch.state.last().reason.rfind("stale obstacle camera", 0), 0u) << watch.state.last().reason;
  std::cout << "blind obstacle camera: " << watch.state.last().reason << "\n";
  testing_utils::waitFor([] { return false; }, 2.0);
  EXPECT_LT(watch.speed(), 0.01) << "moved on while the obstacle camera was blind";

  ASSERT_TRUE(testing_utils::setFault(blind, false));
  EXPECT_TRUE(testing_utils::waitFor([&] { return watch.state.last().phase == "done"; }, 30.0))
      << "did not finish the goal once the camera saw again; controller: " << watch.controller();
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) { return wheelchair_nav::testing_utils::runRosTests(argc, argv, "obstacle_stop_test", 2); }
