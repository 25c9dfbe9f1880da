// Live tuning within the chair: reconfigured limits are clamped to the chair profile's, and
// stop_distance must cover the stopping distance of the limits in force.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/control/chair_limits.hpp"

namespace wheelchair_nav {
namespace {

TEST(ChairLimits, ReconfiguredLimitsAreClampedToTheChairs) {
  const RotateTranslateConfig chair;  // 0.3 m/s, 0.5 rad/s, 0.3 m/s^2, 0.8 rad/s^2
  RotateTranslateConfig asked = chair;
  asked.max_linear_velocity = 2.0;
  asked.max_angular_acceleration = 6.0;
  asked.max_angular_velocity = 0.2;  // below the chair's: allowed
  asked.rotation_gain = 3.0;         // a gain, not a limit
  const std::vector<ClampedLimit> clamped = clampToChairLimits(asked, chair);
  ASSERT_EQ(clamped.size(), 2u);
  EXPECT_EQ(clamped[0].name, "max_linear_velocity");
  EXPECT_EQ(clamped[0].asked, 2.0);
  EXPECT_EQ(clamped[0].used, 0.3);
  EXPECT_EQ(clamped[1].name, "max_angular_acceleration");
  EXPECT_EQ(asked.max_linear_velocity, 0.3);
  EXPECT_EQ(asked.max_angular_acceleration, 0.8);
  EXPECT_EQ(asked.max_angular_velocity, 0.2);
  EXPECT_EQ(asked.rotation_gain, 3.0);
  EXPECT_EQ(describe(clamped), "max_linear_velocity 2 -> 0.3, max_angular_acceleration 6 -> 0.8");
  RotateTranslateConfig nan_asked = chair;
  nan_asked.max_linear_velocity = std::nan("");
  EXPECT_EQ(clampToChairLimits(nan_asked, chair).size(), 1u);
  EXPECT_EQ(nan_asked.max_linear_velocity, 0.3);
}

TEST(ChairLimits, StoppingDistanceIsReactionPlusBraking) {
  // 0.3 m/s for 0.55 s, then v^2 / 2a at 0.3 m/s^2.
  EXPECT_NEAR(stoppingDistance(0.3, 0.3, 0.55), 0.165 + 0.15, 1e-12);
  EXPECT_TRUE(std::isinf(stoppingDistance(0.3, 0.0, 0.55)));
}

TEST(ChairLimits, StopDistanceMustCoverTheStoppingDistance) {
  RotateTranslateConfig k;  // 0.3 m/s, 0.3 m/s^2
  EXPECT_EQ(stopDistanceProblem(0.65, k, 0.55), "");
  k.max_linear_acceleration = 0.05;  // braking 0.9 m
  EXPECT_EQ(stopDistanceProblem(0.65, k, 0.5),
            "stop_distance: 0.65 m is shorter than the stopping distance 1.05 m at 0.30 m/s and 0.05 m/s^2 "
            "(0.15 m in 0.50 s to react, then v^2/2a)");
  k.max_linear_acceleration = 0.3;
  k.max_linear_velocity = 0.6;  // 0.33 m + 0.6 m
  EXPECT_NE(stopDistanceProblem(0.65, k, 0.55), "");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
