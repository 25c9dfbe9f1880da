// The rotate-then-translate law on an ideal unicycle: it reaches waypoints and the goal
// heading, rotates before translating, and respects its limits.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/control/rotate_translate_controller.hpp"

namespace wheelchair_nav {
namespace {

struct DriveResult {
  Pose2D pose;
  bool done = false;
  bool translated_while_rotating = false;
  double max_v = 0, max_w = 0, max_dv = 0;
  VelocityCommand last;  ///< the command of the last step (the one that ended the goal, if done)
};

DriveResult drive(RotateTranslateController& c, Pose2D pose, double seconds = 120.0) {
  DriveResult run;
  const double dt = 0.05;
  VelocityCommand prev;
  for (double t = 0; t < seconds; t += dt) {
    const VelocityCommand cmd = c.update(pose, dt);
    if (c.phase() == ControllerPhase::kRotating && std::abs(cmd.linear) > 1e-9) run.translated_while_rotating = true;
    run.max_v = std::max(run.max_v, std::abs(cmd.linear));
    run.max_w = std::max(run.max_w, std::abs(cmd.angular));
    run.max_dv = std::max(run.max_dv, std::abs(cmd.linear - prev.linear) / dt);
    prev = run.last = cmd;
    pose.x += cmd.linear * std::cos(pose.yaw) * dt;
    pose.y += cmd.linear * std::sin(pose.yaw) * dt;
    pose.yaw = normalizeAngle(pose.yaw + cmd.angular * dt);
    if (c.phase() == ControllerPhase::kDone) {
      run.done = true;
      break;
    }
  }
  run.pose = pose;
  return run;
}

TEST(RotateTranslateController, ReachesWaypointsAndFinalHeading) {
  RotateTranslateConfig cfg;
  RotateTranslateController c(cfg);
  c.setWaypoints({{2.0, 0.0, std::nullopt}, {2.0, 2.0, std::nullopt}, {-1.0, 1.0, M_PI / 2}});
  const DriveResult run = drive(c, Pose2D{});
  ASSERT_TRUE(run.done);
  EXPECT_NEAR(run.pose.x, -1.0, 0.03);
  EXPECT_NEAR(run.pose.y, 1.0, 0.03);
  EXPECT_NEAR(normalizeAngle(run.pose.yaw - M_PI / 2), 0.0, 0.02);
  EXPECT_FALSE(run.translated_while_rotating);
  EXPECT_LE(run.max_v, cfg.max_linear_velocity + 1e-9);
  EXPECT_LE(run.max_w, cfg.max_angular_velocity + 1e-9);
  EXPECT_LE(run.max_dv, cfg.max_linear_acceleration + 1e-6);
}

TEST(RotateTranslateController, TheStepThatEndsTheGoalCommandsAStandstill) {
  // No command follows "done" (the nodelet stops calling), so that step's must be a stop, not
  // the acceleration ramp's last slice of the final turn.
  for (const std::optional<double> heading : {std::optional<double>(1.0), std::optional<double>()}) {
    RotateTranslateController c{RotateTranslateConfig{}};
    c.setWaypoints({{1.0, 0.5, heading}});
    const DriveResult run = drive(c, Pose2D{});
    ASSERT_TRUE(run.done);
    EXPECT_EQ(run.last.linear, 0.0);
    EXPECT_EQ(run.last.angular, 0.0);
    EXPECT_EQ(c.update(run.pose, 0.05).angular, 0.0);
  }
}

TEST(RotateTranslateController, RotatesFirstWhenGoalIsBehind) {
  RotateTranslateController c{RotateTranslateConfig{}};
  c.setWaypoints({{-2.5, 2.5, std::nullopt}});  // the paper's avoidance goal: ~135 deg turn first
  const VelocityCommand first = c.update(Pose2D{}, 0.05);
  EXPECT_EQ(c.phase(), ControllerPhase::kRotating);
  EXPECT_DOUBLE_EQ(first.linear, 0.0);
  EXPECT_GT(first.angular, 0.0);  // left turn is the short way
  const DriveResult run = drive(c, Pose2D{});
  ASSERT_TRUE(run.done);
  EXPECT_NEAR(std::hypot(run.pose.x + 2.5, run.pose.y - 2.5), 0.0, 0.03);
}

TEST(RotateTranslateController, CancelAndStop) {
  RotateTranslateController c{RotateTranslateConfig{}};
  c.setWaypoints({{5.0, 0.0, std::nullopt}});
  for (int i = 0; i < 40; ++i) c.update(Pose2D{0.01 * i, 0, 0}, 0.05);
  c.cancel();
  EXPECT_EQ(c.phase(), ControllerPhase::kIdle);
  const VelocityCommand stop = c.stop();
  EXPECT_EQ(stop.linear, 0.0);
  EXPECT_EQ(stop.angular, 0.0);
  const VelocityCommand idle = c.update(Pose2D{}, 0.05);
  EXPECT_EQ(idle.linear, 0.0);
  EXPECT_EQ(idle.angular, 0.0);
}

TEST(RotateTranslateController, ValidationNamesTheParameter) {
  RotateTranslateConfig cfg;
  EXPECT_EQ(cfg.validate(), "");
  cfg.max_linear_velocity = 0.0;
  EXPECT_NE(cfg.validate().find("max_linear_velocity"), std::string::npos);
  cfg = RotateTranslateConfig{};
  cfg.min_angular_velocity = 2.0;
  EXPECT_NE(cfg.validate().find("min_angular_velocity"), std::string::npos);
}

TEST(RotateTranslateController, LiveRetuningKeepsTheGoalAndRefusesBadLimits) {
  RotateTranslateController c{RotateTranslateConfig{}};
  c.setWaypoints({{2.0, 0.0, std::nullopt}});
  RotateTranslateConfig slower;
  slower.max_linear_velocity = 0.1;
  c.setConfig(slower);
  EXPECT_EQ(c.waypointCount(), 1u);
  const DriveResult run = drive(c, Pose2D{});
  ASSERT_TRUE(run.done);
  EXPECT_LE(run.max_v, 0.1 + 1e-9);
  RotateTranslateConfig bad = slower;
  bad.max_linear_acceleration = -1.0;
  EXPECT_THROW(c.setConfig(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(c.config().max_linear_velocity, 0.1);  // the old ones kept
}

// A NaN goal heading would be a turn that never ends at full angular speed (std::min and the
// clamps pass NaN through as the limit): the goal is refused, and nothing else is driven.
TEST(RotateTranslateController, RefusesANonFiniteWaypoint) {
  RotateTranslateController c{RotateTranslateConfig{}};
  c.setWaypoints({{1.0, 0.0, std::nullopt}});
  ASSERT_EQ(c.phase(), ControllerPhase::kRotating);
  try {
    c.setWaypoints({{1.0, 0.0, std::nullopt}, {2.0, 0.0, std::nan("")}});
    FAIL() << "a NaN goal heading was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 1 of 2 is not finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.phase(), ControllerPhase::kIdle) << "the refused goal must not leave the previous one driving";
  EXPECT_EQ(c.waypointCount(), 0u);
  EXPECT_THROW(c.setWaypoints({{std::nan(""), 0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(c.setWaypoints({{1.0, INFINITY, std::nullopt}}), std::invalid_argument);
}

// Whatever reaches the clamps as NaN (here a NaN heading) is a zero command, never the limit.
TEST(RotateTranslateController, ANaNHeadingCommandsZeroNotTheLimit) {
  RotateTranslateController c{RotateTranslateConfig{}};
  c.setWaypoints({{0.0, 1.0, std::nullopt}});  // to the left: a rotation first
  for (int i = 0; i < 60; ++i) {
    const VelocityCommand cmd = c.update(Pose2D{0.0, 0.0, std::nan("")}, 0.05);
    ASSERT_TRUE(std::isfinite(cmd.linear) && std::isfinite(cmd.angular)) << "step " << i;
    EXPECT_EQ(cmd.angular, 0.0) << "step " << i;
    EXPECT_EQ(cmd.linear, 0.0) << "step " << i;
  }
}

// A tick 1 s late (a loaded machine, a stalled queue) must not skip the acceleration limit:
// the step counts as at most max_time_step (two control periods at 20 Hz).
TEST(RotateTranslateController, ALateTickDoesNotSkipTheAccelerationLimit) {
  RotateTranslateConfig k;  // 0.3 m/s^2, 0.8 rad/s^2
  const double kTwoPeriods = 0.1;  // s: the default max_time_step
  RotateTranslateController c{k};
  c.setWaypoints({{5.0, 0.0, std::nullopt}});  // straight ahead: translation at once
  const VelocityCommand first = c.update(Pose2D{}, 0.05);
  ASSERT_EQ(c.phase(), ControllerPhase::kTranslating);
  EXPECT_NEAR(first.linear, k.max_linear_acceleration * 0.05, 1e-9);
  const VelocityCommand late = c.update(Pose2D{}, 1.0);
  EXPECT_LE(late.linear - first.linear, k.max_linear_acceleration * kTwoPeriods + 1e-9)
      << "a 1 s late tick jumped the velocity from " << first.linear << " to " << late.linear;
  EXPECT_GT(late.linear, first.linear);
  c.setWaypoints({{0.0, 5.0, std::nullopt}});  // to the left: a rotation
  c.stop();
  const VelocityCommand turn = c.update(Pose2D{}, 1.0);
  EXPECT_LE(std::abs(turn.angular), k.max_angular_acceleration * kTwoPeriods + 1e-9);
}

TEST(RotateTranslateController, RefusesAnInvalidConfigAtConstructionNamingTheMember) {
  RotateTranslateConfig bad;
  bad.rotate_tolerance = 0.0;
  try {
    RotateTranslateController c(bad);
    FAIL() << "constructed with rotate_tolerance 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotate_tolerance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
