#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wheelchair_nav/evaluation/trajectory_trail.hpp"

namespace wheelchair_nav {
namespace {

StampedPose2D at(double t, double x, double y = 0.0, double yaw = 0.0) { return {t, Pose2D{x, y, yaw}}; }

TrajectoryTrailConfig fine() {  // 2 cm, 0.05 rad
  TrajectoryTrailConfig c;
  c.min_distance = 0.02;
  c.min_rotation = 0.05;
  return c;
}

TEST(TrajectoryTrail, KeepsAPoseOnlyAfterEnoughMotion) {
  TrajectoryTrail trail(fine());
  EXPECT_TRUE(trail.add(at(0.0, 0.0)));
  EXPECT_FALSE(trail.add(at(0.1, 0.01)));       // 1 cm: under min_distance
  EXPECT_TRUE(trail.add(at(0.2, 0.03)));        // 3 cm from the kept one
  EXPECT_FALSE(trail.add(at(0.3, 0.03, 0.0, 0.02)));
  EXPECT_TRUE(trail.add(at(0.4, 0.03, 0.0, 0.06)));  // turning in place counts
  EXPECT_EQ(trail.poses().size(), 3u);
}

TEST(TrajectoryTrail, YawWrapIsASmallTurn) {
  TrajectoryTrail trail(fine());
  trail.add(at(0.0, 0.0, 0.0, M_PI - 0.01));
  EXPECT_FALSE(trail.add(at(0.1, 0.0, 0.0, -M_PI + 0.01)));  // 0.02 rad across the wrap
}

TEST(TrajectoryTrail, DropsTheOldestBeyondTheCap) {
  TrajectoryTrailConfig config;
  config.max_poses = 3;
  TrajectoryTrail trail(config);
  for (int i = 0; i < 5; ++i) trail.add(at(i, 0.1 * i));
  ASSERT_EQ(trail.poses().size(), 3u);
  EXPECT_DOUBLE_EQ(trail.poses().front().t, 2.0);
}

TEST(TrajectoryTrail, TimeGoingBackStartsOver) {
  TrajectoryTrail trail(TrajectoryTrailConfig{});
  for (int i = 0; i < 5; ++i) trail.add(at(10.0 + i, 0.1 * i));
  EXPECT_TRUE(trail.add(at(1.0, 0.0)));
  EXPECT_EQ(trail.poses().size(), 1u);
  EXPECT_EQ(trail.restarts(), 1u);
}

TEST(TrajectoryTrail, RefusesNonFinitePosesAndBadConfig) {
  TrajectoryTrail trail(TrajectoryTrailConfig{});
  EXPECT_FALSE(trail.add(at(0.0, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_FALSE(trail.add(at(std::numeric_limits<double>::infinity(), 0.0)));
  EXPECT_TRUE(trail.poses().empty());
  TrajectoryTrailConfig bad;
  bad.min_distance = -1.0;
  EXPECT_THROW(TrajectoryTrail{bad}, std::invalid_argument);
  bad = TrajectoryTrailConfig{};
  bad.max_poses = 1;
  EXPECT_EQ(bad.validate().rfind("max_poses", 0), 0u);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
