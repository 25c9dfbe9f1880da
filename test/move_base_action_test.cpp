// The navigation interfaces a standard client uses, through the whole ROS path: the
// move_base action (goal in the map frame, the planner on odom), its feedback and results, the
// chair's motion by ground truth and its commands, the planned paths' orientations, and
// initialpose moving map -> odom. The cases run in order on one simulated chair.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "latest_message.hpp"
#include "nodelet_restart.hpp"
#include "planner_test_grid.hpp"
#include "rostest_utils.hpp"
#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {
namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using actionlib::SimpleClientGoalState;

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  return T;
}

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

double yawOf(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

move_base_msgs::MoveBaseGoal goalAt(double x, double y, double yaw, const std::string& frame = "map") {
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = frame;
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose.position.x = x;
  goal.target_pose.pose.position.y = y;
  goal.target_pose.pose.orientation.z = std::sin(yaw / 2);
  goal.target_pose.pose.orientation.w = std::cos(yaw / 2);
  return goal;
}

class MoveBaseActionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_sub_ = nh_.subscribe<nav_msgs::Path>("planned_path", 10, [this](const nav_msgs::Path::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!m->poses.empty()) paths_.push_back(*m);
    });
    grid_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("obstacle_map/inflated", 1, true);
    grid_pub_.publish(testing_utils::plannerTestGrid("odom"));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    client_ = std::make_unique<Client>(nh_, "move_base", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0))) << "no move_base action server";
    ASSERT_TRUE(testing_utils::waitFor([this] {
      const ros::Time truth_stamp = truth_.last().header.stamp;
      return truth_stamp.isValid() && !truth_stamp.isZero() && !state_.last().header.stamp.isZero() &&
             tf_buffer_.canTransform("odom", "base_link", ros::Time(0)) &&
             tf_buffer_.canTransform("map", "odom", ros::Time(0)) && tf_buffer_.canTransform("mocap", "map", ros::Time(0));
    }, 20.0)) << "no ground truth, controller state or tf";
    testing_utils::waitFor([] { return false; }, 0.5);  // the planner has the grid
    goal_tolerance_ = ros::NodeHandle("path_planner").param("goal_tolerance", 0.0);
    ASSERT_GT(goal_tolerance_, 0.0) << "the planner's goal_tolerance parameter is not set";
  }

  Eigen::Isometry3d lookup(const std::string& target, const std::string& source, const ros::Time& at = ros::Time(0)) {
    return toIsometry(tf_buffer_.lookupTransform(target, source, at, ros::Duration(1.0)).transform);
  }

  /// Where the motion capture puts the chair, in the start frame (= odom, where the encoder
  /// odometry began: the simulator's mocap -> map is the start pose).
  Eigen::Isometry3d truthInOdom() {
    const nav_msgs::Odometry truth = truth_.last();
    const auto& p = truth.pose.pose;
    Eigen::Isometry3d T_mocap_chair = Eigen::Isometry3d::Identity();
    T_mocap_chair.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    T_mocap_chair.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                                 .normalized().toRotationMatrix();
    return T_mocap_start_.inverse() * T_mocap_chair;
  }

  /// The simulated drive at rest (its velocities, after the actuator's lag, under 1 mm/s and
  /// 1 mrad/s) within `sim_seconds`.
  bool comesToRest(double sim_seconds) {
    return testing_utils::waitFor([this] {
      const nav_msgs::Odometry t = truth_.last();
      return std::abs(t.twist.twist.linear.x) < 1e-3 && std::abs(t.twist.twist.angular.z) < 1e-3;
    }, sim_seconds);
  }

  /// The chair has stopped: the drive comes to rest within 2 s of sim time (its lag, 0.15 s,
  /// leaves a tail that from 0.15 m/s still moved 5 mm in the second after a fixed 0.3 s wait:
  /// the flake under load, when a stop reached a faster chair), then for a second the last
  /// command is zero and the truth moves less than 5 mm / 0.005 rad (the mocap noise is far below).
  void expectStopped(const char* when) {
    T_mocap_start_ = lookup("mocap", "map");
    EXPECT_TRUE(comesToRest(2.0)) << when << ": the drive did not come to rest";
    const Eigen::Isometry3d before = truthInOdom();
    testing_utils::waitFor([] { return false; }, 1.0);
    const Eigen::Isometry3d after = truthInOdom();
    EXPECT_LT((after.translation() - before.translation()).head<2>().norm(), 0.005) << when << ": the chair still moves";
    EXPECT_LT(std::abs(yawOf(before.inverse() * after)), 0.005) << when << ": the chair still turns";
    const geometry_msgs::Twist last_cmd = cmd_.last();
    EXPECT_EQ(last_cmd.linear.x, 0.0) << when << ": the last cmd_vel is not a stop";
    EXPECT_EQ(last_cmd.angular.z, 0.0) << when << ": the last cmd_vel is not a stop";
    const std::string phase = state_.last().phase;
    EXPECT_TRUE(phase == "idle" || phase == "done") << when << ": controller " << phase;
  }

  double speedOverHalfASecond() {
    const Eigen::Vector3d a = truthInOdom().translation();
    testing_utils::waitFor([] { return false; }, 0.5);
    return (truthInOdom().translation() - a).head<2>().norm() / 0.5;
  }

  /// Drives to (x, y, yaw) in map; expects SUCCEEDED with the chair there by its estimate
  /// and, within the goal tolerance, by the truth; and stopped.
  void expectReached(double x, double y, double yaw) {
    T_mocap_start_ = lookup("mocap", "map");
    const Eigen::Isometry3d goal_in_odom = lookup("odom", "map") * planar(x, y, yaw);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      feedbacks_ = 0;
      feedback_frame_.clear();
    }
    client_->sendGoal(goalAt(x, y, yaw), Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                      [this](const move_base_msgs::MoveBaseFeedback::ConstPtr& f) {
                        std::lock_guard<std::mutex> lock(mutex_);
                        ++feedbacks_;
                        feedback_frame_ = f->base_position.header.frame_id;
                        feedback_stamped_ = !f->base_position.header.stamp.isZero();
                      });
    ASSERT_TRUE(client_->waitForResult(ros::Duration(60.0))) << "no result for (" << x << ", " << y << ")";
    const SimpleClientGoalState state = client_->getState();
    EXPECT_EQ(state, SimpleClientGoalState::SUCCEEDED) << state.toString() << ": " << state.getText();
    EXPECT_NE(state.getText().find("reached"), std::string::npos) << state.getText();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      EXPECT_GT(feedbacks_, 2);
      EXPECT_EQ(feedback_frame_, "odom") << "feedback is in the planner's map frame";
      EXPECT_TRUE(feedback_stamped_) << "feedback carries the stamp of the chair's pose";
    }
    const Eigen::Isometry3d estimate = lookup("odom", "base_link");
    EXPECT_LT((estimate.translation() - goal_in_odom.translation()).head<2>().norm(), 0.05);
    EXPECT_LT(std::abs(yawOf(goal_in_odom.inverse() * estimate)), 0.05);
    EXPECT_LT((truthInOdom().translation() - goal_in_odom.translation()).head<2>().norm(), goal_tolerance_);
    expectStopped("after SUCCEEDED");
  }

  /// initialpose (rviz's 2D Pose Estimate) saying the chair is at `said` in map; returns its stamp.
  ros::Time publishInitialPose(ros::Publisher& pub, const Eigen::Isometry3d& said) {
    geometry_msgs::PoseWithCovarianceStamped msg;
    msg.header.frame_id = "map";
    msg.header.stamp = ros::Time::now();
    msg.pose.pose.position.x = said.translation().x();
    msg.pose.pose.position.y = said.translation().y();
    msg.pose.pose.orientation.z = std::sin(yawOf(said) / 2);
    msg.pose.pose.orientation.w = std::cos(yawOf(said) / 2);
    msg.pose.covariance[0] = msg.pose.covariance[7] = 0.25;
    msg.pose.covariance[35] = 0.0685;
    pub.publish(msg);
    return msg.header.stamp;
  }

  ros::NodeHandle nh_;
  testing_utils::LatestMessage<nav_msgs::Odometry> truth_{nh_, "ground_truth"};
  testing_utils::LatestMessage<geometry_msgs::Twist> cmd_{nh_, "cmd_vel", 50};
  testing_utils::LatestMessage<ControllerState> state_{nh_, "controller_state"};
  std::mutex mutex_;  // for the feedback and the paths
  int feedbacks_ = 0;
  std::string feedback_frame_;
  bool feedback_stamped_ = false;
  std::vector<nav_msgs::Path> paths_;
  ros::Subscriber path_sub_;
  ros::Publisher grid_pub_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<Client> client_;
  Eigen::Isometry3d T_mocap_start_ = Eigen::Isometry3d::Identity();
  double goal_tolerance_ = 0.0;
};

TEST_F(MoveBaseActionTest, AReachableGoalSucceedsWithThePathsFacingAlongThemselves) {
  expectReached(1.0, 0.5, 0.5);
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_FALSE(paths_.empty()) << "no planned_path";
  const nav_msgs::Path& path = paths_.back();
  ASSERT_GE(path.poses.size(), 2u);
  EXPECT_FALSE(path.header.stamp.isZero()) << "the path carries the stamp of the pose it starts from";
  for (size_t i = 0; i < path.poses.size(); ++i) {
    const auto& q = path.poses[i].pose.orientation;
    EXPECT_NEAR(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w), 1.0, 1e-6) << "pose " << i;
    const double yaw = tf2::getYaw(q);
    if (i + 1 < path.poses.size()) {
      const auto& a = path.poses[i].pose.position;
      const auto& b = path.poses[i + 1].pose.position;
      if (std::hypot(b.x - a.x, b.y - a.y) > 1e-6) {
        EXPECT_NEAR(std::remainder(yaw - std::atan2(b.y - a.y, b.x - a.x), 2 * M_PI), 0.0, 1e-6) << "pose " << i;
      }
    } else {
      EXPECT_NEAR(yaw, 0.5, 1e-6) << "the last pose faces the goal's heading";
    }
  }
}

TEST_F(MoveBaseActionTest, ASecondGoalPreemptsTheFirst) {
  Client first_client(nh_, "move_base", false);
  ASSERT_TRUE(first_client.waitForServer(ros::Duration(10.0)));
  first_client.sendGoal(goalAt(-2.0, 2.0, 0.0));
  ASSERT_TRUE(testing_utils::waitFor([&] { return first_client.getState() == SimpleClientGoalState::ACTIVE; }, 5.0));
  T_mocap_start_ = lookup("mocap", "map");
  ASSERT_TRUE(testing_utils::waitFor([&] { return speedOverHalfASecond() > 0.05; }, 20.0)) << "the first goal never drove";
  expectReached(0.0, -0.5, -1.0);  // the second client's goal
  ASSERT_TRUE(first_client.waitForResult(ros::Duration(1.0)));
  const SimpleClientGoalState first = first_client.getState();
  EXPECT_EQ(first, SimpleClientGoalState::PREEMPTED) << first.toString() << ": " << first.getText();
}

TEST_F(MoveBaseActionTest, GoalsThatCannotBePlannedAreAbortedWithTheReasonAndNoMotion) {
  T_mocap_start_ = lookup("mocap", "map");
  const Eigen::Vector3d start = truthInOdom().translation();
  const auto expectAborted = [&](const move_base_msgs::MoveBaseGoal& goal, const std::string& reason) {
    client_->sendGoal(goal);
    ASSERT_TRUE(client_->waitForResult(ros::Duration(10.0)));
    const SimpleClientGoalState state = client_->getState();
    EXPECT_EQ(state, SimpleClientGoalState::ABORTED) << state.toString() << ": " << state.getText();
    EXPECT_NE(state.getText().find(reason), std::string::npos) << "'" << state.getText() << "' lacks '" << reason << "'";
  };
  expectAborted(goalAt(1.5, 0.0, 0.0), "goal_in_obstacle");   // on the wall
  expectAborted(goalAt(3.0, 3.0, 0.0), "no_path");            // inside the closed box
  expectAborted(goalAt(20000.0, 0.0, 0.0), "goal_invalid");  // off the map, beyond max_grid_cells
  expectAborted(goalAt(0.0, 0.0, 0.0, "no_such_frame"), "no_such_frame");
  expectStopped("after ABORTED");
  EXPECT_LT((truthInOdom().translation() - start).head<2>().norm(), 0.01) << "the chair moved on refused goals";
}

TEST_F(MoveBaseActionTest, ACancelledGoalStopsTheChair) {
  client_->sendGoal(goalAt(-2.0, -2.0, 0.0));
  T_mocap_start_ = lookup("mocap", "map");
  ASSERT_TRUE(testing_utils::waitFor([&] { return speedOverHalfASecond() > 0.05; }, 20.0)) << "the goal never drove";
  client_->cancelGoal();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(5.0)));
  const SimpleClientGoalState state = client_->getState();
  EXPECT_EQ(state, SimpleClientGoalState::PREEMPTED) << state.toString() << ": " << state.getText();
  expectStopped("after a cancel");
  const ControllerState after_cancel = state_.last();
  EXPECT_EQ(after_cancel.phase, "idle");
  EXPECT_EQ(after_cancel.reason, "cancelled");
}

TEST_F(MoveBaseActionTest, InitialPoseResetsMapToOdomAndGoalsFollowIt) {
  ros::Publisher pose_pub = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 1, true);
  ASSERT_TRUE(testing_utils::waitFor([&] { return pose_pub.getNumSubscribers() > 0; }, 10.0));
  const Eigen::Isometry3d map_to_odom_before = lookup("map", "odom");
  // Where the chair is said to be: 0.8 m and 0.4 rad away from where map -> odom puts it.
  const Eigen::Isometry3d said = lookup("map", "base_link") * planar(0.6, -0.53, 0.4);
  const ros::Time said_at = publishInitialPose(pose_pub, said);
  ASSERT_TRUE(testing_utils::waitFor([&] {
    return (lookup("map", "odom").translation() - map_to_odom_before.translation()).norm() > 0.1;
  }, 5.0)) << "map -> odom did not move";
  // map -> odom = T_map_base(said) * T_odom_base(at its stamp)^-1.
  const Eigen::Isometry3d expected = said * lookup("odom", "base_link", said_at).inverse();
  const Eigen::Isometry3d map_to_odom = lookup("map", "odom");
  EXPECT_LT((map_to_odom.translation() - expected.translation()).norm(), 1e-3);
  EXPECT_LT(std::abs(yawOf(expected.inverse() * map_to_odom)), 1e-3);
  // map -> base_link follows once the odometry passes the new map -> odom's stamp (post-dated
  // by the EKF's transform_tolerance, as every correction is): the chair is where it was said to be.
  EXPECT_TRUE(testing_utils::waitFor([&] {
    return (lookup("map", "base_link").translation() - said.translation()).norm() < 0.005;
  }, 2.0)) << "map -> base_link is not the pose given";
  EXPECT_LT(std::abs(yawOf(said.inverse() * lookup("map", "base_link"))), 0.005);
  // A goal in map now lands where the new map -> odom puts it (expectReached checks in odom).
  const Eigen::Isometry3d goal = map_to_odom * planar(0.5, 0.0, 0.0);
  expectReached(goal.translation().x(), goal.translation().y(), yawOf(goal));
}

// Issue 22, finding 6: initialpose while a goal is driven moves map -> odom, so the goal (in
// map) is elsewhere in the planner's frame (odom): the chair stops, a new path is planned to
// where the goal now is, and the goal ends there.
TEST_F(MoveBaseActionTest, InitialPoseWhileDrivingStopsTheChairAndReplans) {
  ros::Publisher pose_pub = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 1, true);
  ASSERT_TRUE(testing_utils::waitFor([&] { return pose_pub.getNumSubscribers() > 0; }, 10.0));
  const Eigen::Isometry3d goal_in_map = lookup("map", "odom") * planar(-2.0, 0.0, 0.0);
  client_->sendGoal(goalAt(goal_in_map.translation().x(), goal_in_map.translation().y(), 0.0));
  T_mocap_start_ = lookup("mocap", "map");
  ASSERT_TRUE(testing_utils::waitFor([&] { return speedOverHalfASecond() > 0.1; }, 20.0)) << "the goal never drove";
  size_t paths_before;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paths_before = paths_.size();
  }
  double slowest = 1e9;
  ros::Subscriber speed_sub = nh_.subscribe<nav_msgs::Odometry>("ground_truth", 100, [&](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    slowest = std::min(slowest, std::abs(m->twist.twist.linear.x));
  });
  publishInitialPose(pose_pub, lookup("map", "base_link") * planar(0.0, 0.5, 0.0));  // 0.5 m to its left
  // A new plan for the goal: a non-empty path ending at the goal by tf's new map -> odom (the
  // planner's stop path is empty; the old plan, made with the old map -> odom, ends 0.5 m off
  // when it is in odom).
  const auto replanned = [&] {
    for (size_t i = paths_before; i < paths_.size(); ++i) {
      const nav_msgs::Path& p = paths_[i];
      if (p.poses.empty()) continue;
      const geometry_msgs::Point& end = p.poses.back().pose.position;
      const Eigen::Vector3d end_in_map = lookup("map", p.header.frame_id) * Eigen::Vector3d(end.x, end.y, 0.0);
      if ((end_in_map - goal_in_map.translation()).head<2>().norm() < 0.25) return true;
    }
    return false;
  };
  EXPECT_TRUE(testing_utils::waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex_);
    return slowest < 0.01 && replanned();
  }, 3.0)) << "no stop (slowest " << slowest << " m/s) and non-empty new path to the goal after initialpose";
  speed_sub.shutdown();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(40.0)));
  const SimpleClientGoalState state = client_->getState();
  EXPECT_EQ(state, SimpleClientGoalState::SUCCEEDED) << state.toString() << ": " << state.getText();
  // Where the goal now is in odom: by the chair's estimate, it is there.
  const Eigen::Vector3d goal_now = lookup("odom", "map") * goal_in_map.translation();
  EXPECT_LT((lookup("odom", "base_link").translation() - goal_now).head<2>().norm(), goal_tolerance_);
}

// Issue 22, finding 6, the controller's side: a path in map, converted into odom once, and
// initialpose moving map -> odom under it: the controller stops ("pose jumped") until a new path.
TEST_F(MoveBaseActionTest, APathInMapStopsWhenMapToOdomJumps) {
  ros::Publisher pose_pub = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 1, true);
  ros::Publisher waypoints_pub = nh_.advertise<nav_msgs::Path>("waypoints", 1, true);
  ASSERT_TRUE(testing_utils::waitFor([&] { return pose_pub.getNumSubscribers() > 0 && waypoints_pub.getNumSubscribers() > 0; }, 10.0));
  nav_msgs::Path path;
  path.header.frame_id = "map";
  path.header.stamp = ros::Time::now();
  // To the farther of two free places in odom, given in map.
  const Eigen::Vector3d chair = lookup("odom", "base_link").translation(), a(0.0, 0.0, 0.0), b(-1.5, 0.5, 0.0);
  const Eigen::Vector3d to_in_map = lookup("map", "odom") * ((chair - a).norm() > (chair - b).norm() ? a : b);
  geometry_msgs::PoseStamped to;
  to.pose.position.x = to_in_map.x();
  to.pose.position.y = to_in_map.y();
  path.poses.push_back(to);
  waypoints_pub.publish(path);
  T_mocap_start_ = lookup("mocap", "map");
  ASSERT_TRUE(testing_utils::waitFor([&] { return speedOverHalfASecond() > 0.1; }, 20.0)) << "the path never drove";
  publishInitialPose(pose_pub, lookup("map", "base_link") * planar(0.0, 0.5, 0.0));
  EXPECT_TRUE(testing_utils::waitFor([&] { return state_.last().reason.rfind("pose jumped", 0) == 0; }, 3.0))
      << state_.last().phase << ": " << state_.last().reason;
  EXPECT_EQ(state_.last().phase, "stopped");
  EXPECT_TRUE(comesToRest(2.0)) << "still driving after map -> odom jumped";
  EXPECT_LT(speedOverHalfASecond(), 0.005);
  waypoints_pub.publish(nav_msgs::Path());  // a stop: the next case starts idle
}

// Issue 22, finding 5: the base controller restarted (unloaded and loaded again in its
// manager) after a goal: the latched waypoints must not drive the chair again.
TEST_F(MoveBaseActionTest, TheControllerRestartedAfterAGoalDoesNotMove) {
  const Eigen::Isometry3d goal = lookup("map", "odom") * planar(-1.0, -1.0, 0.0);
  expectReached(goal.translation().x(), goal.translation().y(), yawOf(goal));
  ASSERT_TRUE(testing_utils::unloadNodelet("/wheelchair_nav_manager", "/base_controller"));
  // Beside the planner's, a path latched while it is down: from before its start, refused.
  ros::Publisher waypoints_pub = nh_.advertise<nav_msgs::Path>("waypoints", 1, true);
  nav_msgs::Path old_path;
  old_path.header.frame_id = "odom";
  old_path.header.stamp = ros::Time::now();
  geometry_msgs::PoseStamped ahead;
  ahead.pose.position.x = lookup("odom", "base_link").translation().x() + 1.0;
  ahead.pose.position.y = lookup("odom", "base_link").translation().y();
  old_path.poses.push_back(ahead);
  waypoints_pub.publish(old_path);
  testing_utils::waitFor([] { return false; }, 0.2);
  const int states = state_.count();
  ASSERT_TRUE(testing_utils::loadNodelet("/wheelchair_nav_manager", "/base_controller", "wheelchair_nav/base_controller"));
  ASSERT_TRUE(testing_utils::waitFor([&] { return state_.count() > states; }, 10.0)) << "the controller did not come back";
  T_mocap_start_ = lookup("mocap", "map");
  const Eigen::Isometry3d before = truthInOdom();
  testing_utils::waitFor([] { return false; }, 3.0);
  const Eigen::Isometry3d after = truthInOdom();
  EXPECT_LT((after.translation() - before.translation()).head<2>().norm(), 0.01) << "the restarted controller drove";
  EXPECT_LT(std::abs(yawOf(before.inverse() * after)), 0.01) << "the restarted controller turned";
  EXPECT_EQ(state_.last().phase, "idle") << state_.last().reason;
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "move_base_action_test", 2);
}
