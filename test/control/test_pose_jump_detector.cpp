// PoseJumpDetector: a pose may move as far as the limits allow between its stamps (plus the
// margin); farther is a jump, and so is a converted-with transform moving at once. Across a
// pose outage the allowed motion is capped at what the chair can cover while the controller is
// blind (pose_timeout of commands, then the braking time); time going back re-baselines.
#include <gtest/gtest.h>

#include <stdexcept>

#include "wheelchair_nav/control/pose_jump_detector.hpp"

namespace wheelchair_nav {
namespace {

// 0.3 m/s, 0.5 rad/s, 0.3 m/s^2, 0.8 rad/s^2, pose_timeout 0.5 s: blind for at most 1.5 s
// (linear), 1.125 s (angular).
PoseJumpLimits limits() { return PoseJumpLimits{0.3, 0.5, 0.3, 0.8, 0.5}; }
PoseJumpDetector detector() { return PoseJumpDetector(PoseJumpConfig{}, limits()); }

TEST(PoseJumpDetector, DrivingAtTheLimitsIsNoJump) {
  PoseJumpDetector d = detector();
  EXPECT_EQ(d.observe({0.0, 0.0, 0.0}, 10.0), "");
  EXPECT_EQ(d.observe({0.015, 0.0, 0.025}, 10.05), "");  // 0.3 m/s, 0.5 rad/s for 50 ms
  EXPECT_EQ(d.observe({0.125, 0.0, 0.025}, 10.1), "");   // 0.11 m in 50 ms: within 0.015 + the 0.1 m margin
  EXPECT_EQ(d.observe({0.125, 0.0, 0.025}, 10.6), "");   // a late pose, unmoved
  EXPECT_EQ(d.observe({0.365, 0.0, 0.025}, 11.1), "");   // 0.24 m in 0.5 s (0.15 + 0.1 allowed)
  EXPECT_NE(d.observe({0.49, 0.0, 0.025}, 11.15), "");   // 0.125 m in 50 ms
}

TEST(PoseJumpDetector, AnOdometryResetToTheOriginIsAJump) {
  PoseJumpDetector d = detector();
  d.observe({2.0, 1.0, 0.3}, 10.0);
  const std::string why = d.observe({0.0, 0.0, 0.0}, 10.05);
  EXPECT_EQ(why.rfind(kPoseJumpedReason, 0), 0u) << why;
  EXPECT_EQ(d.observe({0.01, 0.0, 0.0}, 10.1), "") << "the jumped-to pose is the new reference";
}

TEST(PoseJumpDetector, AnOdometryResetAfterAPoseOutageIsAJump) {
  PoseJumpDetector d = detector();
  d.observe({2.0, 0.0, 0.0}, 10.0);
  // 3 s without a pose: uncapped, 0.3 * 3 + 0.1 = 1.0 m would be allowed, and 2 m after 7 s.
  const std::string why = d.observe({0.0, 0.0, 0.0}, 13.0);
  EXPECT_EQ(why.rfind(kPoseJumpedReason, 0), 0u) << why;
  d.observe({2.0, 0.0, 0.0}, 20.0);
  EXPECT_NE(d.observe({0.0, 0.0, 0.0}, 27.0), "") << "2 m after 7 s blind";
  d.observe({0.0, 0.0, 0.0}, 30.0);
  EXPECT_NE(d.observe({0.0, 0.0, 1.0}, 33.0), "") << "1 rad after 3 s blind (0.5 * 1.125 + 0.1 allowed)";
}

TEST(PoseJumpDetector, MotionWhileBlindWithinTheLimitsIsNoJump) {
  PoseJumpDetector d = detector();
  d.observe({0.0, 0.0, 0.0}, 10.0);
  // Commanded for pose_timeout, then braking: 0.3 * 1.5 + 0.1 = 0.55 m, 0.5 * 1.125 + 0.1 rad.
  EXPECT_EQ(d.observe({0.5, 0.0, 0.6}, 13.0), "");
}

TEST(PoseJumpDetector, TimeGoingBackAllowsOnlyWhatTheChairCanCoverBlind) {
  PoseJumpDetector d = detector();
  d.observe({2.0, 1.0, 0.3}, 100.0);
  // A bag loop or simulator restart: |dt| = 95 s would allow 28.6 m; the time between is unknown.
  const std::string why = d.observe({0.0, 0.0, 0.0}, 5.0);
  EXPECT_EQ(why.rfind(kPoseJumpedReason, 0), 0u) << why;
  EXPECT_DOUBLE_EQ(d.timeWentBack(), 95.0) << "for the caller's warning";
  EXPECT_EQ(d.observe({0.3, 0.0, 0.0}, 1.0), "") << "back again, the pose moved little: a new reference";
  EXPECT_DOUBLE_EQ(d.timeWentBack(), 4.0);
  EXPECT_NE(d.observe({0.6, 0.0, 0.0}, 1.05), "") << "from the new reference";
  EXPECT_DOUBLE_EQ(d.timeWentBack(), 0.0);
  EXPECT_NE(d.observe({0.0, 0.0, 0.0}, 1.04), "") << "a stamp a little out of order allows no more than none";
  EXPECT_DOUBLE_EQ(d.timeWentBack(), 0.0) << "within the tolerance";
}

TEST(PoseJumpDetector, ATurnAtOnceIsAJump) {
  PoseJumpDetector d = detector();
  d.observe({0.0, 0.0, 3.1}, 10.0);
  EXPECT_EQ(d.observe({0.0, 0.0, -3.1}, 10.05), "") << "across +-pi: 0.08 rad";
  EXPECT_NE(d.observe({0.0, 0.0, -2.7}, 10.1), "");
}

TEST(PoseJumpDetector, TheWaypointsTransformMovingAtOnceIsAJump) {
  PoseJumpDetector d = detector();
  EXPECT_EQ(d.observeTransform({1.0, 0.0, 0.0}), "");
  EXPECT_EQ(d.observeTransform({1.02, 0.01, 0.01}), "") << "a correction creeps";
  EXPECT_NE(d.observeTransform({1.5, 0.01, 0.01}), "") << "initialpose";
  d.forget();
  EXPECT_EQ(d.observeTransform({0.0, 0.0, 0.0}), "") << "forgotten: a new reference";
  EXPECT_EQ(d.observe({5.0, 5.0, 0.0}, 1.0), "");
}

TEST(PoseJumpDetector, RefusesBadSettings) {
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{0.0, 0.1}, limits()), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{0.1, NAN}, limits()), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{}, PoseJumpLimits{0.0, 0.5, 0.3, 0.8, 0.5}), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{}, PoseJumpLimits{0.3, 0.5, 0.0, 0.8, 0.5}), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{}, PoseJumpLimits{0.3, 0.5, 0.3, 0.8, NAN}), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
