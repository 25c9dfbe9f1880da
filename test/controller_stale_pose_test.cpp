// Stale pose stops the chair: the test drives the chair towards a waypoint, silences the
// encoders (the simulator's fault injection), and checks with the motion-capture truth that
// the chair stops within the pose timeout plus braking, that the controller says why, and
// that it completes the goal once the encoders are back.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <atomic>
#include <mutex>

#include "rostest_utils.hpp"
#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {

TEST(ControllerStalePose, StopsOnStalePoseAndResumesWhenFresh) {
  ros::NodeHandle nh;
  std::mutex mutex;
  nav_msgs::Odometry truth;
  ControllerState state;
  bool have_truth = false, have_state = false;
  ros::Subscriber truth_sub = nh.subscribe<nav_msgs::Odometry>("ground_truth", 10, [&](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    truth = *m;
    have_truth = true;
  });
  ros::Subscriber state_sub = nh.subscribe<ControllerState>("controller_state", 10, [&](const ControllerState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    state = *m;
    have_state = true;
  });
  const auto speed = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return std::abs(truth.twist.twist.linear.x) + std::abs(truth.twist.twist.angular.z);
  };
  const auto phase = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return state.phase;
  };
  ros::Publisher goal_pub = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  ros::ServiceClient dropout = nh.serviceClient<std_srvs::SetBool>("simulator/set_encoder_dropout");
  ASSERT_TRUE(dropout.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return have_truth && have_state && !state.pose_stale;
  }, 60.0));

  nav_msgs::Path path;
  path.header.frame_id = "odom";
  path.header.stamp = ros::Time::now();
  geometry_msgs::PoseStamped wp;
  wp.header = path.header;
  wp.pose.position.x = 2.5;
  path.poses.push_back(wp);
  goal_pub.publish(path);
  ASSERT_TRUE(testing_utils::waitFor([&] { return speed() > 0.2; }, 30.0)) << "the chair never got going";

  std_srvs::SetBool silence;
  silence.request.data = true;
  ASSERT_TRUE(dropout.call(silence));
  const ros::Time silenced = ros::Time::now();
  double x_at_silence;
  {
    std::lock_guard<std::mutex> lock(mutex);
    x_at_silence = truth.pose.pose.position.x;
  }
  // pose_timeout (0.5 s) + the chair's lag and deceleration from 0.3 m/s (< 1 s).
  EXPECT_TRUE(testing_utils::waitFor([&] { return speed() < 0.005; }, 2.0)) << "still moving 2 s after the pose went stale";
  EXPECT_LT((ros::Time::now() - silenced).toSec(), 2.0);
  EXPECT_EQ(phase(), "stopped");
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(state.reason, "stale pose");
    EXPECT_TRUE(state.pose_stale);
    EXPECT_LT(truth.pose.pose.position.x - x_at_silence, 0.4) << "coasted too far";
  }
  // Stays stopped while blind.
  testing_utils::waitFor([] { return false; }, 2.0);
  EXPECT_LT(speed(), 0.005);

  silence.request.data = false;
  ASSERT_TRUE(dropout.call(silence));
  ASSERT_TRUE(testing_utils::waitFor([&] { return phase() == "done"; }, 30.0)) << "did not finish the goal after recovery";
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_NEAR(truth.pose.pose.position.x, 2.5, 0.05);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "controller_stale_pose_test", 2);
}
