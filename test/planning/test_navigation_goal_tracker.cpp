#include <gtest/gtest.h>

#include "validation_expectations.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"

namespace wheelchair_nav {
namespace {

const Eigen::Vector2d kGoal(2.0, 1.0);

ControllerReport report(uint32_t id, const std::string& phase, const std::string& reason = "") {
  return ControllerReport{id, phase, reason};
}

/// A tracker that has heard the controller (goal id 4) and drives kGoal on one path.
class DrivingTracker : public ::testing::Test {
 protected:
  void SetUp() override {
    tracker.onControllerReport(report(4, "idle"), 0.0, Eigen::Vector2d::Zero());
    ASSERT_EQ(tracker.start(kGoal, 1.0), GoalVerdict::kActive);
    tracker.pathSent(1.0);
  }
  NavigationGoalTracker tracker{NavigationGoalConfig{}};
};

TEST(NavigationGoalTracker, RefusesAbsurdConfig) {
  const auto no_goal_tolerance = [](NavigationGoalConfig& c) { c.goal_tolerance = 0.0; };
  test::expectProblemsName(NavigationGoalConfig{}, test::KeyAt::kAnywhere, {{"goal_tolerance", no_goal_tolerance}});
  EXPECT_THROW(NavigationGoalTracker{test::edited(NavigationGoalConfig{}, no_goal_tolerance)}, std::invalid_argument);
  EXPECT_THROW(NavigationGoalTracker{test::edited(NavigationGoalConfig{}, [](auto& c) { c.stopped_timeout = NAN; })},
               std::invalid_argument);
}

TEST(NavigationGoalTracker, AbortsAGoalWhenTheControllerWasNeverHeard) {
  NavigationGoalTracker tracker{NavigationGoalConfig{}};
  EXPECT_EQ(tracker.start(kGoal, 0.0), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("controller_state"), std::string::npos) << tracker.text();
  tracker.onControllerReport(report(0, "idle"), 0.5, std::nullopt);
  EXPECT_EQ(tracker.start(Eigen::Vector2d(NAN, 0.0), 1.0), GoalVerdict::kAborted);
  EXPECT_EQ(tracker.start(kGoal, 1.0), GoalVerdict::kActive);
}

TEST_F(DrivingTracker, SucceedsWhenTheControllerIsDoneNearTheGoal) {
  EXPECT_EQ(tracker.onControllerReport(report(5, "rotating"), 1.1, Eigen::Vector2d::Zero()), GoalVerdict::kActive);
  EXPECT_TRUE(tracker.controllerOnGoal());
  EXPECT_EQ(tracker.onControllerReport(report(5, "done"), 9.0, Eigen::Vector2d(2.05, 1.0)), GoalVerdict::kSucceeded);
  EXPECT_NE(tracker.text().find("0.050 m"), std::string::npos) << tracker.text();
  EXPECT_FALSE(tracker.active());
}

TEST_F(DrivingTracker, ADoneReportAboutAnEarlierPathIsNotTheGoals) {
  // The controller's 1 Hz "done" of the path before, still reported before it took this one.
  EXPECT_EQ(tracker.onControllerReport(report(4, "done"), 1.2, kGoal), GoalVerdict::kActive);
  EXPECT_FALSE(tracker.controllerOnGoal());
  // A replan: two paths out, the report counting only the first still is not about the latest.
  tracker.onControllerReport(report(5, "translating"), 2.0, Eigen::Vector2d(0.5, 0.0));
  tracker.pathSent(2.1);
  EXPECT_EQ(tracker.onControllerReport(report(5, "done"), 2.2, kGoal), GoalVerdict::kActive);
  EXPECT_EQ(tracker.onControllerReport(report(6, "done"), 5.0, kGoal), GoalVerdict::kSucceeded);
}

TEST_F(DrivingTracker, DoneFarFromTheGoalOrWithoutAPoseIsAborted) {
  tracker.onControllerReport(report(5, "translating"), 1.5, Eigen::Vector2d::Zero());
  EXPECT_EQ(tracker.onControllerReport(report(5, "done"), 6.0, Eigen::Vector2d(1.5, 1.0)), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("0.500 m from the goal"), std::string::npos) << tracker.text();

  tracker.start(kGoal, 7.0);
  tracker.pathSent(7.0);
  EXPECT_EQ(tracker.onControllerReport(report(6, "done"), 8.0, std::nullopt), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("no pose"), std::string::npos) << tracker.text();
}

TEST_F(DrivingTracker, APathTheControllerNeverTakesIsAbortedAfterTheTimeout) {
  EXPECT_EQ(tracker.update(2.9, kGoal), GoalVerdict::kActive);
  EXPECT_EQ(tracker.update(3.1, kGoal), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("did not take the path"), std::string::npos) << tracker.text();
}

TEST_F(DrivingTracker, StoppedTooLongIsAbortedWithTheControllersReason) {
  tracker.onControllerReport(report(5, "translating"), 1.5, Eigen::Vector2d::Zero());
  EXPECT_EQ(tracker.onControllerReport(report(5, "stopped", "obstacle 0.40 m ahead"), 2.0, Eigen::Vector2d::Zero()),
            GoalVerdict::kActive);
  EXPECT_EQ(tracker.update(21.9, Eigen::Vector2d::Zero()), GoalVerdict::kActive);
  // Driving again resets the watch; stopping again starts it anew.
  tracker.onControllerReport(report(5, "translating"), 21.95, Eigen::Vector2d::Zero());
  tracker.onControllerReport(report(5, "stopped", "stale pose"), 22.0, Eigen::Vector2d::Zero());
  EXPECT_EQ(tracker.update(41.9, Eigen::Vector2d::Zero()), GoalVerdict::kActive);
  EXPECT_EQ(tracker.update(42.1, Eigen::Vector2d::Zero()), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("stale pose"), std::string::npos) << tracker.text();
}

TEST_F(DrivingTracker, ANewPathWhileStoppedRestartsTheWatch) {
  tracker.onControllerReport(report(5, "stopped", "obstacle 0.40 m ahead"), 2.0, Eigen::Vector2d::Zero());
  tracker.pathSent(15.0);  // replanned around the obstacle
  tracker.onControllerReport(report(6, "rotating"), 15.1, Eigen::Vector2d::Zero());
  EXPECT_EQ(tracker.update(30.0, Eigen::Vector2d::Zero()), GoalVerdict::kActive);
}

TEST_F(DrivingTracker, LosingTheChairsPoseAborts) {
  tracker.onControllerReport(report(5, "translating"), 1.1, Eigen::Vector2d::Zero());
  EXPECT_EQ(tracker.update(2.0, Eigen::Vector2d::Zero()), GoalVerdict::kActive);
  EXPECT_EQ(tracker.update(2.9, std::nullopt), GoalVerdict::kActive);  // pose_timeout 1 s
  EXPECT_EQ(tracker.update(3.1, std::nullopt), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("no pose of the chair"), std::string::npos) << tracker.text();
}

TEST_F(DrivingTracker, TheControllerDroppingThePathOrRestartingAborts) {
  EXPECT_EQ(tracker.onControllerReport(report(5, "idle", "goal rejected: waypoint is not finite"), 1.1, kGoal),
            GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("goal rejected"), std::string::npos) << tracker.text();

  tracker.start(kGoal, 2.0);
  tracker.pathSent(2.0);
  EXPECT_EQ(tracker.onControllerReport(report(0, "idle"), 2.1, kGoal), GoalVerdict::kAborted);
  EXPECT_NE(tracker.text().find("restarted"), std::string::npos) << tracker.text();
}

TEST_F(DrivingTracker, PlanFailureAbortsWithItsReasonAndClearEndsWithoutVerdict) {
  EXPECT_EQ(tracker.planFailed("goal_in_obstacle"), GoalVerdict::kAborted);
  EXPECT_EQ(tracker.text(), "goal_in_obstacle");
  EXPECT_EQ(tracker.planFailed("again"), GoalVerdict::kAborted) << "a finished goal is not aborted twice";
  EXPECT_EQ(tracker.text(), "goal_in_obstacle");

  tracker.start(kGoal, 3.0);
  tracker.clear();
  EXPECT_EQ(tracker.verdict(), GoalVerdict::kNone);
  EXPECT_EQ(tracker.update(100.0, std::nullopt), GoalVerdict::kNone);
}

TEST_F(DrivingTracker, StopsSentAfterTheGoalEndedKeepTheCountRight) {
  tracker.onControllerReport(report(5, "translating"), 1.1, Eigen::Vector2d::Zero());
  tracker.clear();
  tracker.pathSent(2.0);  // the stop of the cancelled goal
  tracker.start(kGoal, 2.5);
  tracker.pathSent(2.5);
  // The stop's report (6) must not count as the new path's (7).
  EXPECT_EQ(tracker.onControllerReport(report(6, "done"), 2.6, kGoal), GoalVerdict::kActive);
  EXPECT_FALSE(tracker.controllerOnGoal());
  EXPECT_EQ(tracker.onControllerReport(report(7, "done"), 3.0, kGoal), GoalVerdict::kSucceeded);
}

// The path's id (its stamp, ns) in the reports: a path another publisher sent (counted by the
// controller, not by the planner) is not taken for the goal's, even when the counts agree.
TEST(NavigationGoalTracker, AReportAboutAnotherPublishersPathIsNotTheGoals) {
  NavigationGoalTracker tracker{NavigationGoalConfig{}};
  tracker.onControllerReport(ControllerReport{4, "idle", "", 0}, 0.0, Eigen::Vector2d::Zero());
  ASSERT_EQ(tracker.start(kGoal, 1.0), GoalVerdict::kActive);
  tracker.pathSent(1.0, 100000000000);
  // Before the controller took it, a user's path (stamp 100.5 s) arrived: its report counts 5.
  EXPECT_EQ(tracker.onControllerReport(ControllerReport{5, "done", "", 100500000000}, 1.1, kGoal), GoalVerdict::kActive);
  EXPECT_FALSE(tracker.controllerOnGoal());
  EXPECT_EQ(tracker.onControllerReport(ControllerReport{6, "done", "", 100000000000}, 5.0, kGoal), GoalVerdict::kSucceeded);
}

// On a real chair (use_sim_time false) the stamps are wall time, ~1.7e9 s, where a double's
// step is ~240 ns: the planner's paths 1 ns apart (a stop, then the goal's path) must still be
// told apart, so the ids are compared as exact nanoseconds.
TEST(NavigationGoalTracker, WallTimeStampsOneNanosecondApartAreDifferentPaths) {
  const int64_t stop = 1700000000123456789;  // ns
  const int64_t goal_path = stop + 1;         // the goal's path: 1 ns after the stop
  NavigationGoalTracker tracker{NavigationGoalConfig{}};
  tracker.onControllerReport(ControllerReport{4, "idle", "", 0}, 0.0, Eigen::Vector2d::Zero());
  ASSERT_EQ(tracker.start(kGoal, 1.0), GoalVerdict::kActive);
  tracker.pathSent(1.0, goal_path);
  // The count agrees (5) but the report echoes the stop's stamp: it is not about the goal's path.
  EXPECT_EQ(tracker.onControllerReport(ControllerReport{5, "done", "", stop}, 1.1, kGoal), GoalVerdict::kActive);
  EXPECT_FALSE(tracker.controllerOnGoal());
  EXPECT_FALSE(tracker.controllerOnLatestPath()) << "a report about the stop passed for the latest path";
  EXPECT_EQ(tracker.onControllerReport(ControllerReport{6, "done", "", goal_path}, 5.0, kGoal), GoalVerdict::kSucceeded);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
