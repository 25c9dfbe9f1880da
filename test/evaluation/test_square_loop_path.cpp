#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/evaluation/square_loop_path.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SquareLoopPath, ClockwiseLoopDrivesThenTurnsRight) {
  // 2 m at 0.5 m/s: 4 s to the first corner, then pi/2 at 1 rad/s.
  const Pose2D corner = clockwiseSquareLoopPose(4.0, 2.0, 0.5, 1.0);
  EXPECT_NEAR(corner.x, 2.0, 1e-12);
  EXPECT_NEAR(corner.y, 0.0, 1e-12);
  EXPECT_NEAR(corner.yaw, 0.0, 1e-12);
  const Pose2D turned = clockwiseSquareLoopPose(4.0 + 0.5 * kPi, 2.0, 0.5, 1.0);
  EXPECT_NEAR(turned.x, 2.0, 1e-12);
  EXPECT_NEAR(turned.yaw, -0.5 * kPi, 1e-12);
  const Pose2D second_side = clockwiseSquareLoopPose(4.0 + 0.5 * kPi + 2.0, 2.0, 0.5, 1.0);
  EXPECT_NEAR(second_side.x, 2.0, 1e-12);
  EXPECT_NEAR(second_side.y, -1.0, 1e-12);
  EXPECT_EQ(clockwiseSquareLoopPose(0.0, 2.0, 0.5, 1.0).x, 0.0);
}

TEST(SquareLoopPath, BothLoopsEndWhereTheyStarted) {
  const std::vector<Pose2D> keys = bothSquareLoopsKeyframes();
  ASSERT_EQ(keys.size(), 18u);  // per loop: the start, then each corner before and after its turn
  EXPECT_EQ(keys[1].x, 2.0);
  EXPECT_EQ(keys[3].y, -2.0);  // the first loop turns right
  EXPECT_EQ(keys[9].x, 0.0);
  EXPECT_EQ(keys[9].y, 0.0);   // the second loop starts again at the origin
  EXPECT_EQ(keys[12].y, 2.0);  // and turns left
  EXPECT_NEAR(keys[8].yaw, -2.0 * kPi, 1e-12);  // yaw keeps counting
  EXPECT_NEAR(keys[17].yaw, 2.0 * kPi, 1e-12);
}

TEST(SquareLoopPath, SamplesSpreadEvenlyByCost) {
  // Two straight metres, then a turn of pi/2 that costs 1 m at 2/pi m/rad: 3 m in 6 steps.
  const std::vector<Pose2D> keys{{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {2.0, 0.0, 0.5 * kPi}};
  const std::vector<Pose2D> poses = sampleKeyframePath(keys, 6, 2.0 / kPi);
  ASSERT_EQ(poses.size(), 6u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(poses[i].x, 0.5 * i, 1e-12);
  EXPECT_NEAR(poses[5].x, 2.0, 1e-12);
  EXPECT_NEAR(poses[5].yaw, 0.25 * kPi, 1e-12);
  EXPECT_TRUE(sampleKeyframePath(keys, 0, 0.5).empty());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
