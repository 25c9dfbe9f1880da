// ICP-updated motion control (paper IV-B): waypoints of a 1.5 x 1.5 m square given in the map
// frame, the controller on map -> base_link. On the paper's uncalibrated platform the chair
// must end, by the motion-capture truth, back at its start (where the encoders alone would put
// it tens of centimetres off), while its encoder odometry shows the drift it was spared.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2/utils.h>

#include <cmath>

#include "latest_message.hpp"
#include "rostest_utils.hpp"
#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {

TEST(FusedControl, SquareOnTheCorrectedPoseEndsAtTheStart) {
  ros::NodeHandle nh;
  testing_utils::LatestMessage<nav_msgs::Odometry> truth(nh, "ground_truth"), odom(nh, "odom");
  testing_utils::LatestMessage<ControllerState> state(nh, "controller_state");
  ros::Publisher goal_pub = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  ASSERT_TRUE(testing_utils::waitFor([&] {
    return truth.received() && odom.received() && state.received() && !state.last().pose_stale;
  }, 60.0)) << "no fresh map -> base_link for the controller";
  testing_utils::waitFor([] { return false; }, 2.0);  // a pause: ICP takes its first frames

  nav_msgs::Path path;
  path.header.frame_id = "map";
  path.header.stamp = ros::Time::now();
  const double corners[4][2] = {{1.5, 0.0}, {1.5, 1.5}, {0.0, 1.5}, {0.0, 0.0}};
  for (const auto& c : corners) {
    geometry_msgs::PoseStamped wp;
    wp.header = path.header;
    wp.pose.position.x = c[0];
    wp.pose.position.y = c[1];
    wp.pose.orientation.w = 1.0;  // used for the last one: end facing the start heading
    path.poses.push_back(wp);
  }
  goal_pub.publish(path);
  ASSERT_TRUE(testing_utils::waitFor([&] {
    const std::string phase = state.last().phase;
    return phase != "done" && phase != "idle";
  }, 20.0)) << "the controller never took the square";
  ASSERT_TRUE(testing_utils::waitFor([&] { return state.last().phase == "done"; }, 120.0))
      << "the square was not completed; phase " << state.last().phase;
  testing_utils::waitFor([] { return false; }, 1.0);  // settle

  const nav_msgs::Odometry truth_at_end = truth.last(), odom_at_end = odom.last();
  const auto& p = truth_at_end.pose.pose;
  const double truth_err = std::hypot(p.position.x, p.position.y);
  const double truth_heading_deg = std::abs(tf2::getYaw(p.orientation)) * 180.0 / M_PI;
  const auto& o = odom_at_end.pose.pose;
  const double odom_vs_truth = std::hypot(o.position.x - p.position.x, o.position.y - p.position.y);
  std::cout << "truth at the end: " << truth_err << " m from the start, heading " << truth_heading_deg
            << " deg; encoder odometry " << odom_vs_truth << " m from the truth\n";
  EXPECT_LT(truth_err, 0.08);
  EXPECT_LT(truth_heading_deg, 2.0);
  // The encoders drifted: steering on them would have ended this far off.
  EXPECT_GT(odom_vs_truth, 0.15);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) { return wheelchair_nav::testing_utils::runRosTests(argc, argv, "fused_control_test", 2); }
