// Stale pose stops the chair: the test drives the chair towards a waypoint, silences the
// encoders (the simulator's fault injection), and checks with the motion-capture truth that
// the chair stops within the pose timeout plus braking, that the controller says why, and
// that it completes the goal once the encoders are back. Also: encoder readings stamped 5 s
// ahead (a driver's clock off) stop the chair within the pose timeout, and a live retuning to
// 2 m/s is clamped to the chair profile's limit; a pose in tf stamped 5 s ahead stops the chair.
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "drive_fixture.hpp"
#include "rostest_utils.hpp"

namespace wheelchair_nav {

TEST(ControllerStalePose, StopsOnStalePoseAndResumesWhenFresh) {
  ros::NodeHandle nh;
  testing_utils::DriveWatch watch(nh);
  const auto phase = [&] { return watch.state.last().phase; };
  ros::ServiceClient dropout = nh.serviceClient<std_srvs::SetBool>("simulator/set_encoder_dropout");
  ASSERT_TRUE(dropout.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.heard() && !watch.state.last().pose_stale; }, 60.0));

  watch.sendGoal(2.5);
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.speed() > 0.2; }, 30.0)) << "the chair never got going";

  ASSERT_TRUE(testing_utils::setFault(dropout, true));
  const ros::Time silenced = ros::Time::now();
  const double x_at_silence = watch.truth.last().pose.pose.position.x;
  // pose_timeout (0.5 s) + the chair's lag and deceleration from 0.3 m/s (< 1 s).
  EXPECT_TRUE(testing_utils::waitFor([&] { return watch.speed() < 0.005; }, 2.0)) << "still moving 2 s after the pose went stale";
  EXPECT_LT((ros::Time::now() - silenced).toSec(), 2.0);
  EXPECT_EQ(phase(), "stopped");
  const ControllerState stopped = watch.state.last();
  EXPECT_EQ(stopped.reason, "stale pose");
  EXPECT_TRUE(stopped.pose_stale);
  EXPECT_LT(watch.truth.last().pose.pose.position.x - x_at_silence, 0.4) << "coasted too far";
  // Stays stopped while blind.
  testing_utils::waitFor([] { return false; }, 2.0);
  EXPECT_LT(watch.speed(), 0.005);

  ASSERT_TRUE(testing_utils::setFault(dropout, false));
  ASSERT_TRUE(testing_utils::waitFor([&] { return phase() == "done"; }, 30.0)) << "did not finish the goal after recovery";
  EXPECT_NEAR(watch.truth.last().pose.pose.position.x, 2.5, 0.05);
}

// The chair's profile (config/chairs/paper.yaml) allows 0.3 m/s; the reconfigure server's range
// 2 m/s. What the server reports back is what the controller uses.
TEST(ControllerStalePose, ReconfigureTo2MetresPerSecondIsClampedToTheChairProfile) {
  ros::NodeHandle nh;
  ros::ServiceClient set = nh.serviceClient<dynamic_reconfigure::Reconfigure>("base_controller/set_parameters");
  ASSERT_TRUE(set.waitForExistence(ros::Duration(30.0)));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter fast;
  fast.name = "max_linear_velocity";
  fast.value = 2.0;
  srv.request.config.doubles.push_back(fast);
  ASSERT_TRUE(set.call(srv));
  bool reported = false;
  for (const auto& d : srv.response.config.doubles) {
    if (d.name != "max_linear_velocity") continue;
    reported = true;
    EXPECT_DOUBLE_EQ(d.value, 0.3) << "the controller took " << d.value << " m/s; the chair profile allows 0.3";
  }
  EXPECT_TRUE(reported);
  double param = 0.0;  // the server writes the reported config back to its parameters
  ASSERT_TRUE(nh.getParam("base_controller/max_linear_velocity", param));
  EXPECT_DOUBLE_EQ(param, 0.3);
}

// One encoder driver's clock 5 s ahead: kept, its readings would stay tf's newest pose for 5 s,
// fresh by age, and the odometry would reset to the origin when the stamps came back. The
// encoder odometry refuses them (their ticks come with the next good reading): the pose goes
// stale, the chair stops within the pose timeout, and once the clock agrees again it finishes
// its goal where the truth says, the odometry never reset.
TEST(ControllerStalePose, EncoderReadingsStampedAheadStopTheChair) {
  ros::NodeHandle nh;
  testing_utils::DriveWatch watch(nh);
  ros::ServiceClient ahead = nh.serviceClient<std_srvs::SetBool>("simulator/set_encoder_future_stamp");
  ASSERT_TRUE(ahead.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.heard() && !watch.state.last().pose_stale; }, 60.0));

  // 1.5 m along x, within the free area x in [-0.6, 2.6]
  const double goal_x = watch.truth.last().pose.pose.position.x > 1.0 ? 0.5 : 2.0;
  watch.sendGoal(goal_x);
  ASSERT_TRUE(testing_utils::waitFor([&] { return std::abs(watch.truth.last().twist.twist.linear.x) > 0.2; }, 40.0))
      << "the chair never got going";

  ASSERT_TRUE(testing_utils::setFault(ahead, true));
  const ros::Time faulted = ros::Time::now();
  // pose_timeout (0.5 s) + the chair's lag and deceleration from 0.3 m/s (< 1 s).
  EXPECT_TRUE(testing_utils::waitFor([&] { return watch.speed() < 0.005; }, 2.0))
      << "still moving 2 s after the encoder readings went 5 s ahead; controller: " << watch.controller();
  EXPECT_LT((ros::Time::now() - faulted).toSec(), 2.0);
  EXPECT_EQ(watch.state.last().phase, "stopped");
  EXPECT_EQ(watch.state.last().reason.rfind("stale pose", 0), 0u) << watch.state.last().reason;
  EXPECT_TRUE(watch.state.last().pose_stale);
  testing_utils::waitFor([] { return false; }, 2.0);  // stays stopped while the stamps are ahead
  EXPECT_LT(watch.speed(), 0.005);

  ASSERT_TRUE(testing_utils::setFault(ahead, false));
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.state.last().phase == "done"; }, 30.0))
      << "did not finish the goal once the stamps were right; controller: " << watch.controller();
  EXPECT_NEAR(watch.truth.last().pose.pose.position.x, goal_x, 0.05) << "the odometry lost its way (a reset?)";
}

// A pose source with nothing in between to refuse its stamps (a driver that publishes
// odom -> base_link itself) and its clock 5 s ahead: tf's newest pose is then frozen, stamped in
// the future, "fresh" by age. The controller's own freshness rule must stop the chair.
TEST(ControllerStalePose, APoseStampedAheadInTfStopsTheChair) {
  ros::NodeHandle nh;
  testing_utils::DriveWatch watch(nh);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  tf2_ros::TransformBroadcaster broadcaster;
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.heard() && !watch.state.last().pose_stale; }, 60.0));
  const double goal_x = watch.truth.last().pose.pose.position.x > 1.0 ? 0.5 : 2.0;
  watch.sendGoal(goal_x);
  ASSERT_TRUE(testing_utils::waitFor([&] { return std::abs(watch.truth.last().twist.twist.linear.x) > 0.2; }, 40.0))
      << "the chair never got going";

  geometry_msgs::TransformStamped frozen;
  ASSERT_NO_THROW(frozen = buffer.lookupTransform("odom", "base_link", ros::Time(0)));
  const ros::Time lied = ros::Time::now();
  ros::Timer liar = nh.createTimer(ros::Duration(0.05), [&](const ros::TimerEvent&) {
    frozen.header.stamp = ros::Time::now() + ros::Duration(5.0);
    broadcaster.sendTransform(frozen);
  });
  EXPECT_TRUE(testing_utils::waitFor([&] { return watch.speed() < 0.005; }, 2.0))
      << "still moving 2 s after the pose in tf went 5 s ahead; controller: " << watch.controller();
  EXPECT_LT((ros::Time::now() - lied).toSec(), 2.0);
  EXPECT_EQ(watch.state.last().phase, "stopped");
  EXPECT_EQ(watch.state.last().reason.rfind("stale pose: stamped", 0), 0u) << watch.state.last().reason;
  testing_utils::waitFor([] { return false; }, 2.0);  // stays stopped while the pose is ahead
  EXPECT_LT(watch.speed(), 0.005);

  liar.stop();  // the driver's clock right again: once the clock has passed its stamps, the pose is live
  ASSERT_TRUE(testing_utils::waitFor([&] { return !watch.state.last().pose_stale; }, 10.0));
  watch.sendGoal(goal_x);  // the goal again: the chair finishes it on the live pose
  ASSERT_TRUE(testing_utils::waitFor([&] { return watch.state.last().phase == "done"; }, 30.0))
      << "did not finish the goal on the live pose; controller: " << watch.controller();
  EXPECT_NEAR(watch.truth.last().pose.pose.position.x, goal_x, 0.05);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::testing_utils::runRosTests(argc, argv, "controller_stale_pose_test", 2);
}
