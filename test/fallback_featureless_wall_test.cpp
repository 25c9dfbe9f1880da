// ICP fallback: in front of a single wall (the lateral direction is unobservable) and with
// the depth gone for 5 s, the fused estimate must use the encoders where the registration
// cannot constrain the motion, and end no worse than encoder-only odometry.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <mutex>

#include "rostest_utils.hpp"
#include "wheelchair_nav/ControllerState.h"
#include "wheelchair_nav/IncrementFusion.h"

namespace wheelchair_nav {

TEST(FallbackFeaturelessWall, FusedEndsNoWorseThanEncoders) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::string phase;
  int fused = 0, rejected = 0, partial = 0;
  ros::Subscriber state_sub = nh.subscribe<ControllerState>("controller_state", 10, [&](const ControllerState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    phase = m->goal_id >= 1 ? m->phase : "";
  });
  ros::Subscriber fusion_sub = nh.subscribe<IncrementFusion>("ekf_correction/fusion", 100, [&](const IncrementFusion::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    ++(m->icp_used ? fused : rejected);
    if (m->icp_used && m->constrained_directions < 6) ++partial;
  });
  ros::ServiceClient depth = nh.serviceClient<std_srvs::SetBool>("simulator/set_depth_dropout");
  ros::ServiceClient finish = nh.serviceClient<std_srvs::Trigger>("evaluator/finish");
  ASSERT_TRUE(depth.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(finish.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return fused + rejected > 30;  // the ICP and the filter are running
  }, 30.0));

  // Towards the wall, turn 30 deg in place, on for 1 m: the encoders' heading error from the
  // turn becomes position error on the last leg.
  ros::Publisher goal_pub = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  nav_msgs::Path path;
  path.header.frame_id = "odom";
  path.header.stamp = ros::Time::now();  // the controller refuses unstamped paths
  for (const auto& [x, y] : {std::pair{1.0, 0.0}, {1.0 + std::cos(M_PI / 6), std::sin(M_PI / 6)}}) {
    geometry_msgs::PoseStamped wp;
    wp.header.frame_id = "odom";
    wp.pose.position.x = x;
    wp.pose.position.y = y;
    wp.pose.orientation.w = 0.0;  // no heading goal
    path.poses.push_back(wp);
  }
  goal_pub.publish(path);

  testing_utils::waitFor([] { return false; }, 1.0);
  std_srvs::SetBool lose;
  lose.request.data = true;
  ASSERT_TRUE(depth.call(lose));
  testing_utils::waitFor([] { return false; }, 5.0);
  lose.request.data = false;
  ASSERT_TRUE(depth.call(lose));
  ASSERT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return phase == "done";
  }, 60.0)) << "the goal was not completed";
  testing_utils::waitFor([] { return false; }, 1.5);  // let the chair settle

  std_srvs::Trigger call;
  ASSERT_TRUE(finish.call(call) && call.response.success) << call.response.message;
  const TrajectoryEvaluation::ConstPtr encoder = testing_utils::waitForEvaluation(nh, "encoder", 5.0);
  const TrajectoryEvaluation::ConstPtr fused_eval = testing_utils::waitForEvaluation(nh, "fused", 5.0);
  ASSERT_TRUE(encoder && fused_eval);
  std::lock_guard<std::mutex> lock(mutex);
  ROS_INFO("featureless wall: encoder %.3f m / %.2f deg, fused %.3f m / %.2f deg; %d fused (%d partially), %d rejected",
           encoder->final_pos_err_m, encoder->heading_err_deg, fused_eval->final_pos_err_m, fused_eval->heading_err_deg,
           fused, partial, rejected);
  EXPECT_GT(rejected, 100) << "5 s without depth must have been bridged by the encoders";
  EXPECT_GT(partial, 0) << "a single wall must leave some directions unconstrained";
  EXPECT_LE(fused_eval->final_pos_err_m, encoder->final_pos_err_m);
  EXPECT_LE(fused_eval->heading_err_deg, encoder->heading_err_deg);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "fallback_featureless_wall_test", 2);
}
