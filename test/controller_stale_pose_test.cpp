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

#include "latest_message.hpp"
#include "rostest_utils.hpp"
#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {

TEST(ControllerStalePose, StopsOnStalePoseAndResumesWhenFresh) {
  ros::NodeHandle nh;
  testing_utils::LatestMessage<nav_msgs::Odometry> truth(nh, "ground_truth");
  testing_utils::LatestMessage<ControllerState> state(nh, "controller_state");
  const auto speed = [&] {
    const nav_msgs::Odometry t = truth.last();
    return std::abs(t.twist.twist.linear.x) + std::abs(t.twist.twist.angular.z);
  };
  const auto phase = [&] { return state.last().phase; };
  ros::Publisher goal_pub = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  ros::ServiceClient dropout = nh.serviceClient<std_srvs::SetBool>("simulator/set_encoder_dropout");
  ASSERT_TRUE(dropout.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] { return truth.received() && state.received() && !state.last().pose_stale; }, 60.0));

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
  const double x_at_silence = truth.last().pose.pose.position.x;
  // pose_timeout (0.5 s) + the chair's lag and deceleration from 0.3 m/s (< 1 s).
  EXPECT_TRUE(testing_utils::waitFor([&] { return speed() < 0.005; }, 2.0)) << "still moving 2 s after the pose went stale";
  EXPECT_LT((ros::Time::now() - silenced).toSec(), 2.0);
  EXPECT_EQ(phase(), "stopped");
  const ControllerState stopped = state.last();
  EXPECT_EQ(stopped.reason, "stale pose");
  EXPECT_TRUE(stopped.pose_stale);
  EXPECT_LT(truth.last().pose.pose.position.x - x_at_silence, 0.4) << "coasted too far";
  // Stays stopped while blind.
  testing_utils::waitFor([] { return false; }, 2.0);
  EXPECT_LT(speed(), 0.005);

  silence.request.data = false;
  ASSERT_TRUE(dropout.call(silence));
  ASSERT_TRUE(testing_utils::waitFor([&] { return phase() == "done"; }, 30.0)) << "did not finish the goal after recovery";
  EXPECT_NEAR(truth.last().pose.pose.position.x, 2.5, 0.05);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "controller_stale_pose_test", 2);
}
