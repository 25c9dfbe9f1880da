// The planner's answers to goals, through the whole ROS path (grid topic, goal topic, tf,
// waypoints to the controller, the chair's motion by ground truth).
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <Eigen/Core>
#include <cmath>

#include "latest_message.hpp"
#include "nodelet_restart.hpp"
#include "planner_test_grid.hpp"
#include "rostest_utils.hpp"

namespace wheelchair_nav {
namespace {

class PlannerGoals : public ::testing::Test {
 protected:
  void SetUp() override {
    grid_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("obstacle_map/inflated", 1, true);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1);
    grid_pub_.publish(testing_utils::plannerTestGrid());
    ASSERT_TRUE(testing_utils::waitFor([this] { return goal_pub_.getNumSubscribers() > 0; }, 30.0));
    testing_utils::waitFor([] { return false; }, 1.0);  // the planner gets the grid and the odometry
  }

  /// Sends a goal, waits for the planner's answer; returns it.
  std::string sendGoal(double x, double y) {
    const int before = status_.count();
    geometry_msgs::PoseStamped goal;
    goal.header.frame_id = "odom";
    goal.header.stamp = ros::Time::now();
    goal.pose.position.x = x;
    goal.pose.position.y = y;
    goal.pose.orientation.w = 1.0;
    goal_pub_.publish(goal);
    EXPECT_TRUE(testing_utils::waitFor([&] { return status_.count() > before; }, 10.0));
    return status_.last().data;
  }

  double distanceFromStart() {
    const nav_msgs::Odometry truth = truth_.last();
    return std::hypot(truth.pose.pose.position.x, truth.pose.pose.position.y);
  }

  Eigen::Vector2d truthXY() {
    const nav_msgs::Odometry truth = truth_.last();
    return Eigen::Vector2d(truth.pose.pose.position.x, truth.pose.pose.position.y);
  }

  ros::NodeHandle nh_;
  testing_utils::LatestMessage<nav_msgs::Odometry> truth_{nh_, "ground_truth"};
  testing_utils::LatestMessage<std_msgs::String> status_{nh_, "planner/status"};
  testing_utils::LatestMessage<nav_msgs::Path> waypoints_{nh_, "waypoints"};
  ros::Publisher grid_pub_, goal_pub_;
};

TEST_F(PlannerGoals, RefusesBadGoalsWithoutMovingThenDrivesAroundTheWall) {
  EXPECT_EQ(sendGoal(1.5, 0.0), "failed: goal_in_obstacle");
  EXPECT_EQ(sendGoal(3.0, 3.0), "failed: no_path");  // inside the closed box
  EXPECT_EQ(sendGoal(20000.0, 0.0), "failed: goal_invalid");  // off the map, beyond max_grid_cells
  testing_utils::waitFor([] { return false; }, 2.0);
  EXPECT_LT(distanceFromStart(), 0.01) << "the chair moved on a goal that was refused";
  EXPECT_TRUE(waypoints_.last().poses.empty()) << "a refused goal must cancel, not drive";

  const std::string status = sendGoal(3.0, 0.0);  // behind the wall
  EXPECT_EQ(status.rfind("planned", 0), 0u) << status;
  {
    const nav_msgs::Path waypoints = waypoints_.last();
    ASSERT_GE(waypoints.poses.size(), 2u);
    // Around the wall: some waypoint passes beyond its end (|y| > 1 m + inflation).
    double max_abs_y = 0.0;
    for (const auto& p : waypoints.poses) max_abs_y = std::max(max_abs_y, std::abs(p.pose.position.y));
    EXPECT_GT(max_abs_y, 1.0);
  }
  EXPECT_TRUE(testing_utils::waitFor([this] { return distanceFromStart() > 0.3; }, 30.0)) << "the chair never drove";
}

// Issue 22, finding 6: the encoder odometry restarted while a goal drives (its pose jumps back
// to the origin): the controller stops ("pose jumped") and the planner replans from the new pose.
TEST_F(PlannerGoals, AnOdometryRestartWhileDrivingStopsAndReplans) {
  if (distanceFromStart() < 0.6) sendGoal(3.0, 0.0);
  ASSERT_TRUE(testing_utils::waitFor([this] { return distanceFromStart() > 0.6; }, 30.0)) << "the chair never drove";
  ASSERT_TRUE(testing_utils::unloadNodelet("/wheelchair_nav_manager", "/encoder_odometry"));
  ASSERT_TRUE(testing_utils::loadNodelet("/wheelchair_nav_manager", "/encoder_odometry", "wheelchair_nav/encoder_odometry"));
  EXPECT_TRUE(testing_utils::waitFor([this] {
    return status_.last().data.rfind("replanned (the chair's pose jumped)", 0) == 0;
  }, 5.0)) << status_.last().data;
}

// Issue 22, finding 7: a goal driving, its pose lost (the encoder odometry gone), a new goal
// that finds no fresh pose of the chair: it fails, and the failure stops the chair for good
// (an empty path): when the pose returns, the old path does not resume.
TEST_F(PlannerGoals, AGoalThatFindsNoPoseStopsTheChairForGood) {
  sendGoal(-2.0, -2.0);
  ASSERT_TRUE(testing_utils::waitFor([this] {
    const Eigen::Vector2d a = truthXY();
    testing_utils::waitFor([] { return false; }, 0.3);
    return (truthXY() - a).norm() > 0.02;
  }, 20.0)) << "the first goal never drove";
  ASSERT_TRUE(testing_utils::unloadNodelet("/wheelchair_nav_manager", "/encoder_odometry"));
  testing_utils::waitFor([] { return false; }, 3.0);  // older than the planner's pose_timeout (1 s)
  const std::string status = sendGoal(-2.0, 2.0);
  EXPECT_NE(status.find("no pose"), std::string::npos) << status;
  EXPECT_TRUE(waypoints_.last().poses.empty()) << "a goal that failed left a path to drive";
  ASSERT_TRUE(testing_utils::loadNodelet("/wheelchair_nav_manager", "/encoder_odometry", "wheelchair_nav/encoder_odometry"));
  testing_utils::waitFor([] { return false; }, 1.0);
  const Eigen::Vector2d before = truthXY();
  testing_utils::waitFor([] { return false; }, 3.0);
  EXPECT_LT((truthXY() - before).norm(), 0.01) << "the chair moved again once its pose returned";
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) { return wheelchair_nav::testing_utils::runRosTests(argc, argv, "planner_goals_test", 2); }
