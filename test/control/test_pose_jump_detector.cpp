// PoseJumpDetector: a pose may move as far as the limits allow between its stamps (plus the
// margin); farther is a jump, and so is a converted-with transform moving at once.
#include <gtest/gtest.h>

#include <stdexcept>

#include "wheelchair_nav/control/pose_jump_detector.hpp"

namespace wheelchair_nav {
namespace {

PoseJumpDetector detector() { return PoseJumpDetector(PoseJumpConfig{}, 0.3, 0.5); }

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
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{0.0, 0.1}, 0.3, 0.5), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{0.1, NAN}, 0.3, 0.5), std::invalid_argument);
  EXPECT_THROW(PoseJumpDetector(PoseJumpConfig{}, 0.0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
