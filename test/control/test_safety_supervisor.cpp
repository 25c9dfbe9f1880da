// The controller's safety policy: each stop reason (stale or missing pose, non-finite pose,
// stale obstacle camera, obstacle ahead, clock standing still) and the recovery from it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "validation_expectations.hpp"
#include "wheelchair_nav/control/safety_supervisor.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SafetySupervisorConfig withObstacles() {
  SafetySupervisorConfig c;
  c.watch_obstacles = true;
  return c;  // pose_timeout 0.5, obstacle_timeout 0.5, stop_distance 0.65, clock_timeout 0.5
}

TEST(SafetySupervisor, StalePoseStopsUntilAFreshOne) {
  SafetySupervisor s{SafetySupervisorConfig{}};
  EXPECT_TRUE(s.poseStale());  // no pose seen yet
  EXPECT_EQ(s.poseAge(), -1.0);
  SafetyVerdict v = s.checkPose(10.0, 9.8, true);
  EXPECT_TRUE(v.go());
  EXPECT_TRUE(s.poseStaleChanged());
  EXPECT_FALSE(s.poseStale());
  EXPECT_NEAR(s.poseAge(), 0.2, 1e-12);
  EXPECT_TRUE(s.checkPose(10.1, 9.8, true).go());
  EXPECT_FALSE(s.poseStaleChanged());
  v = s.checkPose(10.4, 9.8, true);  // 0.6 s old
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "stale pose");
  EXPECT_TRUE(s.poseStaleChanged());
  EXPECT_TRUE(s.checkPose(10.5, 10.45, true).go());  // recovers by itself
  EXPECT_TRUE(s.poseStaleChanged());
}

TEST(SafetySupervisor, NoPoseIsStale) {
  SafetySupervisor s{SafetySupervisorConfig{}};
  EXPECT_TRUE(s.checkPose(10.0, 10.0, true).go());
  const SafetyVerdict v = s.checkPose(10.1, std::nullopt, true);
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "stale pose");
  EXPECT_NEAR(s.poseAge(), 0.0, 1e-12);  // the last pose seen's
}

TEST(SafetySupervisor, NonFinitePoseStops) {
  SafetySupervisor s{SafetySupervisorConfig{}};
  const SafetyVerdict v = s.checkPose(10.0, 10.0, false);
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "non-finite pose");
  EXPECT_FALSE(s.poseStale());  // fresh, but not usable
  EXPECT_TRUE(s.checkPose(10.1, 10.1, true).go());
  // A stale pose is reported as stale, whatever it holds.
  EXPECT_EQ(s.checkPose(20.0, 10.1, false).reason, "stale pose");
}

TEST(SafetySupervisor, WithoutObstacleCameraForwardIsFree) {
  SafetySupervisor s{SafetySupervisorConfig{}};
  s.observeObstacle(10.0, 0.1);
  EXPECT_TRUE(s.checkForward(100.0).go());
}

TEST(SafetySupervisor, StaleObstacleCameraStopsUntilFresh) {
  SafetySupervisor s{withObstacles()};
  SafetyVerdict v = s.checkForward(10.0);  // never seen
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "stale obstacle camera");
  EXPECT_EQ(s.obstacleAge(10.0), -1.0);
  s.observeObstacle(10.0, kInf);
  EXPECT_TRUE(s.checkForward(10.3).go());
  EXPECT_NEAR(s.obstacleAge(10.3), 0.3, 1e-12);
  EXPECT_EQ(s.checkForward(10.6).reason, "stale obstacle camera");
  s.observeObstacle(10.55, kInf);
  EXPECT_TRUE(s.checkForward(10.6).go());  // not held: fresh again, it goes on
}

TEST(SafetySupervisor, ObstacleHoldsUntilANewGoal) {
  SafetySupervisor s{withObstacles()};
  s.observeObstacle(10.0, 0.70);
  EXPECT_TRUE(s.checkForward(10.1).go());  // beyond stop_distance
  s.observeObstacle(10.1, 0.52);
  SafetyVerdict v = s.checkForward(10.2);
  EXPECT_EQ(v.action, SafetyAction::kHold);
  EXPECT_EQ(v.reason, "obstacle 0.52 m ahead (held until a new goal)");
  s.observeObstacle(10.3, kInf);  // gone from view (the Kinect is blind near): still held
  v = s.checkForward(10.4);
  EXPECT_EQ(v.action, SafetyAction::kHold);
  EXPECT_EQ(v.reason, "obstacle 0.52 m ahead (held until a new goal)");  // the distance that held it
  s.newGoal();
  EXPECT_TRUE(s.checkForward(10.4).go());
  s.observeObstacle(10.5, 0.30);  // still there after the new goal: held again
  EXPECT_EQ(s.checkForward(10.6).reason, "obstacle 0.30 m ahead (held until a new goal)");
  s.newGoal();
  EXPECT_EQ(s.checkForward(11.5).reason, "stale obstacle camera");  // staleness first
}

// A pose stamped ahead (a driver's clock off, one reading stamped 5 s ahead) would stay the
// newest pose in tf for those 5 s: frozen, yet "fresh". Beyond future_tolerance it is stale.
TEST(SafetySupervisor, PoseStampedInTheFutureStops) {
  SafetySupervisor s{SafetySupervisorConfig{}};  // future_tolerance 0.05 s
  EXPECT_TRUE(s.checkPose(10.0, 10.04, true).go());  // within the tolerance: clocks differ a little
  const SafetyVerdict v = s.checkPose(10.1, 15.1, true);
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "stale pose: stamped 5.00 s in the future");
  EXPECT_TRUE(s.poseStale());
  EXPECT_TRUE(s.poseStaleChanged());
  EXPECT_TRUE(s.checkPose(15.2, 15.1, true).go());  // once the clock has caught up it is a pose again
}

TEST(SafetySupervisor, ObstacleViewStampedInTheFutureStopsForwardMotion) {
  SafetySupervisor s{withObstacles()};
  s.observeObstacle(15.0, kInf);  // stamped 5 s ahead of the tick at 10 s
  const SafetyVerdict v = s.checkForward(10.0);
  EXPECT_EQ(v.action, SafetyAction::kStop);
  EXPECT_EQ(v.reason, "stale obstacle camera: view stamped 5.00 s in the future");
  s.observeObstacle(10.02, kInf);
  EXPECT_TRUE(s.checkForward(10.0).go());  // within future_tolerance
}

TEST(SafetySupervisor, ARefusedViewSaysWhyTheCameraIsStale) {
  SafetySupervisor s{withObstacles()};
  s.observeObstacle(10.0, kInf);
  s.refuseObstacleView("3% valid points");  // a covered lens: not a view, the last one ages
  EXPECT_TRUE(s.checkForward(10.3).go());
  EXPECT_EQ(s.checkForward(10.6).reason, "stale obstacle camera (last cloud refused: 3% valid points)");
  s.observeObstacle(10.55, kInf);  // a usable view again
  EXPECT_TRUE(s.checkForward(10.6).go());
  EXPECT_EQ(s.checkForward(11.2).reason, "stale obstacle camera");
}

TEST(SafetySupervisor, ClockStandingStillAndRunningAgain) {
  SafetySupervisor s{SafetySupervisorConfig{}};
  using Event = SafetySupervisor::ClockEvent;
  EXPECT_EQ(s.watchClock(0.0, 1000.0), Event::kNone);  // no clock yet
  EXPECT_EQ(s.watchClock(5.0, 1000.0), Event::kNone);
  EXPECT_EQ(s.watchClock(5.0, 1000.4), Event::kNone);  // within clock_timeout
  EXPECT_EQ(s.watchClock(5.0, 1000.6), Event::kPaused);
  EXPECT_EQ(s.watchClock(5.0, 1001.0), Event::kNone);  // one zero command per pause
  EXPECT_EQ(s.recentClockPause(5.0), "");
  EXPECT_EQ(s.watchClock(5.1, 1003.0), Event::kResumed);
  EXPECT_DOUBLE_EQ(s.clockPause(), 3.0);
  EXPECT_EQ(s.recentClockPause(6.0), "the clock stood still for 3.0 s (wall): a zero velocity was sent");
  EXPECT_EQ(s.recentClockPause(8.2), "");  // 3 s of ROS time later
  EXPECT_EQ(s.watchClock(5.2, 1003.1), Event::kNone);
}

TEST(SafetySupervisor, RefusesBadTimeouts) {
  const auto no_pose_timeout = [](SafetySupervisorConfig& c) { c.pose_timeout = 0.0; };
  test::expectProblemsName(SafetySupervisorConfig{}, test::KeyAt::kAnywhere, {
      {"pose_timeout", no_pose_timeout},
      {"clock_timeout", [](auto& c) { c.clock_timeout = std::nan(""); }},
      {"future_tolerance", [](auto& c) { c.future_tolerance = -0.1; }},
  });
  EXPECT_THROW(SafetySupervisor{test::edited(SafetySupervisorConfig{}, no_pose_timeout)}, std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
