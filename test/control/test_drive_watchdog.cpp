#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "wheelchair_nav/control/drive_watchdog.hpp"

namespace wheelchair_nav {
namespace {

DriveWatchdogConfig defaults() { return DriveWatchdogConfig{}; }

}  // namespace

TEST(DriveWatchdog, PassesAFreshCommandAndZeroesItAfterTheTimeout) {
  DriveWatchdog watchdog(defaults());
  EXPECT_DOUBLE_EQ(watchdog.output(1.0).linear, 0.0);
  EXPECT_EQ(watchdog.reason(), "no command yet");
  watchdog.observe({0.3, 0.1}, 1.0);
  const DriveCommand fresh = watchdog.output(1.19);
  EXPECT_DOUBLE_EQ(fresh.linear, 0.3);
  EXPECT_DOUBLE_EQ(fresh.angular, 0.1);
  EXPECT_TRUE(watchdog.passing());
  // The controller fell silent (its manager died): zero after 0.2 s, and it stays zero.
  const DriveCommand silent = watchdog.output(1.21);
  EXPECT_DOUBLE_EQ(silent.linear, 0.0);
  EXPECT_DOUBLE_EQ(silent.angular, 0.0);
  EXPECT_FALSE(watchdog.passing());
  EXPECT_EQ(watchdog.reason(), "no command for 0.21 s (timeout 0.20 s)");
  EXPECT_DOUBLE_EQ(watchdog.output(5.0).linear, 0.0);
  EXPECT_EQ(watchdog.timeouts(), 1u);
  // A fresh command drives again, ramped up from the zero at the chair's acceleration.
  watchdog.observe({0.2, 0.0}, 5.0);
  EXPECT_NEAR(watchdog.output(5.01).linear, 0.3 * 0.01, 1e-12);
}

TEST(DriveWatchdog, SaysWhenItStopsAMovingChairNotAnIdleOne) {
  DriveWatchdog watchdog(defaults());
  watchdog.observe({0.0, 0.0}, 1.0);  // an idle controller's last word
  watchdog.output(1.0);
  watchdog.output(2.0);
  EXPECT_FALSE(watchdog.stoppedAMovingChair());
  watchdog.observe({0.3, 0.0}, 2.0);
  watchdog.output(2.0);
  watchdog.output(2.1);
  EXPECT_FALSE(watchdog.justStoppedAMovingChair());
  watchdog.output(2.3);
  EXPECT_TRUE(watchdog.justStoppedAMovingChair());
  EXPECT_TRUE(watchdog.stoppedAMovingChair());
  EXPECT_DOUBLE_EQ(watchdog.lastPassed().linear, 0.3);
  watchdog.output(2.4);
  EXPECT_FALSE(watchdog.justStoppedAMovingChair());  // said once
  EXPECT_TRUE(watchdog.stoppedAMovingChair());
  watchdog.observe({0.0, 0.0}, 3.0);
  watchdog.output(3.0);
  EXPECT_FALSE(watchdog.stoppedAMovingChair());
}

// A controller that stalled past the timeout does not know the drive was zeroed and resumes at
// its old speed: the drive must come back up at the chair's accelerations, not in one step.
TEST(DriveWatchdog, RampsBackUpAfterZeroingAMovingChair) {
  DriveWatchdog watchdog(defaults());  // 0.3 m/s^2, 0.8 rad/s^2
  watchdog.observe({0.3, 0.4}, 1.0);
  EXPECT_DOUBLE_EQ(watchdog.output(1.0).linear, 0.3);  // normal driving: passed as it is
  for (double t = 1.02; t < 1.5; t += 0.02) watchdog.output(t);  // silent: zero
  ASSERT_TRUE(watchdog.stoppedAMovingChair());
  double t = 1.5;
  watchdog.observe({0.3, 0.4}, t);  // the stalled controller, back at its old speed
  const DriveCommand first = watchdog.output(t);
  EXPECT_LE(first.linear, 0.3 * 0.02 + 1e-12) << "a step from zero to the old speed";
  EXPECT_LE(first.angular, 0.8 * 0.02 + 1e-12);
  double linear = first.linear, angular = first.angular;
  for (int i = 0; i < 100; ++i) {
    t += 0.02;
    watchdog.observe({0.3, 0.4}, t);
    const DriveCommand out = watchdog.output(t);
    EXPECT_LE(out.linear - linear, 0.3 * 0.02 + 1e-9);
    EXPECT_LE(out.angular - angular, 0.8 * 0.02 + 1e-9);
    linear = out.linear;
    angular = out.angular;
  }
  EXPECT_DOUBLE_EQ(linear, 0.3);  // back at the command after 1 s of ramp
  EXPECT_DOUBLE_EQ(angular, 0.4);
  // A stop, or slowing down, passes at once: braking is the drive's.
  watchdog.observe({0.0, -0.1}, t + 0.02);
  const DriveCommand stop = watchdog.output(t + 0.02);
  EXPECT_DOUBLE_EQ(stop.linear, 0.0);
  EXPECT_DOUBLE_EQ(stop.angular, -0.1);
}

TEST(DriveWatchdog, ZeroOnTheWallClockWhenRosTimeStandsStill) {
  DriveWatchdog watchdog(defaults());
  watchdog.observe({0.3, 0.0}, 10.0);
  watchdog.output(10.0);
  EXPECT_FALSE(watchdog.clockStoodStill(10.0, 500.0));  // first look
  EXPECT_FALSE(watchdog.clockStoodStill(10.0, 500.1));
  EXPECT_TRUE(watchdog.clockStoodStill(10.0, 500.25));  // the clock's source died
  EXPECT_FALSE(watchdog.clockStoodStill(10.0, 500.3));  // said once: zero already sent
  // The clock runs again: the command comes back ramped, not in one step.
  watchdog.observe({0.3, 0.0}, 10.02);
  EXPECT_FALSE(watchdog.clockStoodStill(10.02, 500.4));
  EXPECT_LE(watchdog.output(10.02).linear, 0.3 * 0.2 + 1e-12);
  // An idle chair is no reason to speak.
  DriveWatchdog idle(defaults());
  idle.observe({0.0, 0.0}, 10.0);
  idle.output(10.0);
  idle.clockStoodStill(10.0, 500.0);
  EXPECT_FALSE(idle.clockStoodStill(10.0, 501.0));
}

TEST(DriveWatchdog, TimeGoingBackIsNotFresh) {
  DriveWatchdog watchdog(defaults());
  watchdog.observe({0.3, 0.0}, 100.0);
  // A looping bag or a reset simulator: now is before the command was received.
  EXPECT_DOUBLE_EQ(watchdog.output(90.0).linear, 0.0);
  EXPECT_EQ(watchdog.reason(), "the clock went back 10.00 s since the last command");
}

TEST(DriveWatchdog, RefusesANonFiniteCommand) {
  DriveWatchdog watchdog(defaults());
  watchdog.observe({std::numeric_limits<double>::quiet_NaN(), 0.0}, 1.0);
  EXPECT_DOUBLE_EQ(watchdog.output(1.0).linear, 0.0);
  EXPECT_EQ(watchdog.reason(), "non-finite command refused");
  watchdog.observe({0.1, std::numeric_limits<double>::infinity()}, 1.1);
  EXPECT_DOUBLE_EQ(watchdog.output(1.1).angular, 0.0);
  EXPECT_FALSE(watchdog.passing());
}

TEST(DriveWatchdog, RefusesAbsurdConfigNamingTheMember) {
  DriveWatchdogConfig c = defaults();
  EXPECT_EQ(c.validate(), "");
  c.timeout = 0.0;
  EXPECT_EQ(c.validate(), "timeout: must be in (0, 2] s");
  c.timeout = 30.0;
  EXPECT_EQ(c.validate(), "timeout: must be in (0, 2] s");
  c = defaults();
  c.rate = 5.0;  // one message per timeout is not a watchdog
  EXPECT_EQ(c.validate(), "rate: must be in [2 / timeout, 1000] Hz");
  c = defaults();
  c.future_tolerance = 0.3;
  EXPECT_EQ(c.validate(), "future_tolerance: must be in [0, timeout)");
  c = defaults();
  c.max_linear_acceleration = 0.0;
  EXPECT_EQ(c.validate(), "max_linear_acceleration: must be finite and > 0");
  c.timeout = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DriveWatchdog{c}, std::invalid_argument);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
