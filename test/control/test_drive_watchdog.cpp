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
  // A fresh command drives again.
  watchdog.observe({0.2, 0.0}, 5.0);
  EXPECT_DOUBLE_EQ(watchdog.output(5.01).linear, 0.2);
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
  c.timeout = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DriveWatchdog{c}, std::invalid_argument);
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
