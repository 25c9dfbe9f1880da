// Encoder odometry core: integration, wrap-around, glitches, time going back, covariance.
#include <gtest/gtest.h>

#include <cmath>

#include "validation_expectations.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"

namespace wheelchair_nav {
namespace {

constexpr uint32_t kTpr = 4096;
constexpr double kRadius = 0.17;
double ticksFor(double metres) { return metres / (2.0 * M_PI * kRadius) * kTpr; }

TEST(EncoderOdometry, StraightRunIntegratesDistance) {
  EncoderOdometry odo{EncoderOdometryConfig{}};
  EXPECT_EQ(odo.update(1.0, 0, 0, kTpr), EncoderUpdate::kInitialized);
  for (int i = 1; i <= 100; ++i) {
    const int64_t t = std::llround(ticksFor(0.003 * i));
    EXPECT_EQ(odo.update(1.0 + 0.01 * i, t, t, kTpr), EncoderUpdate::kUpdated);
  }
  EXPECT_NEAR(odo.pose().x, 0.3, 1e-3);
  EXPECT_NEAR(odo.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(odo.linearVelocity(), 0.3, 0.05);
  EXPECT_GT(odo.covariance()(0, 0), 0.0);
  EXPECT_GT(odo.covariance()(2, 2), 0.0);
}

TEST(EncoderOdometry, WrappedCountersGiveTheSamePose) {
  // Same motion, once from 0 and once from just below the 32-bit wrap.
  EncoderOdometry plain{EncoderOdometryConfig{}}, wrapped{EncoderOdometryConfig{}};
  const int64_t offset = int64_t{INT32_MAX} - 500;
  for (int i = 0; i <= 200; ++i) {
    const int64_t l = std::llround(ticksFor(0.002 * i)), r = std::llround(ticksFor(0.0025 * i));
    plain.update(1.0 + 0.01 * i, l, r, kTpr);
    // As the int32 message field carries them: two's complement of the low 32 bits.
    const auto as_int32 = [](int64_t v) { return int64_t{static_cast<int32_t>(static_cast<uint32_t>(wrapTicks(v, 32)))}; };
    wrapped.update(1.0 + 0.01 * i, as_int32(l + offset), as_int32(r + offset), kTpr);
  }
  EXPECT_DOUBLE_EQ(plain.pose().x, wrapped.pose().x);
  EXPECT_DOUBLE_EQ(plain.pose().y, wrapped.pose().y);
  EXPECT_DOUBLE_EQ(plain.pose().yaw, wrapped.pose().yaw);
  EXPECT_GT(plain.pose().x, 0.3);
}

TEST(EncoderOdometry, SixteenBitCounterWraps) {
  EncoderOdometryConfig cfg;
  cfg.counter_bits = 16;
  EncoderOdometry odo(cfg);
  double x_expected = 0.0;
  for (int i = 0; i <= 1000; ++i) {  // 3 m at 0.3 m/s: several 16-bit wraps
    const int64_t t = std::llround(ticksFor(0.003 * i));
    odo.update(1.0 + 0.01 * i, wrapTicks(t, 16), wrapTicks(t, 16), kTpr);
    x_expected = t * 2.0 * M_PI * kRadius / kTpr;
  }
  EXPECT_NEAR(odo.pose().x, x_expected, 1e-9);
}

TEST(EncoderOdometry, SingleGlitchIsRejectedAndMotionContinues) {
  EncoderOdometry odo{EncoderOdometryConfig{}};
  int64_t t = 0;
  odo.update(1.0, 0, 0, kTpr);
  for (int i = 1; i <= 50; ++i) {
    t += 10;
    odo.update(1.0 + 0.01 * i, t, t, kTpr);
  }
  const Pose2D before = odo.pose();
  EXPECT_EQ(odo.update(1.51, t + 200000, t + 10, kTpr), EncoderUpdate::kRejectedGlitch);
  EXPECT_DOUBLE_EQ(odo.pose().x, before.x);
  EXPECT_EQ(odo.update(1.52, t + 20, t + 20, kTpr), EncoderUpdate::kUpdated);
  EXPECT_NEAR(odo.pose().x - before.x, 20 * 2.0 * M_PI * kRadius / kTpr, 1e-9);
}

TEST(EncoderOdometry, PersistentJumpIsTakenAsNewReference) {
  EncoderOdometryConfig cfg;
  cfg.max_consecutive_rejections = 3;
  EncoderOdometry odo(cfg);
  odo.update(1.0, 0, 0, kTpr);
  odo.update(1.01, 10, 10, kTpr);
  EXPECT_EQ(odo.update(1.02, 500000, 500000, kTpr), EncoderUpdate::kRejectedGlitch);
  EXPECT_EQ(odo.update(1.03, 500010, 500010, kTpr), EncoderUpdate::kRejectedGlitch);
  EXPECT_EQ(odo.update(1.04, 500020, 500020, kTpr), EncoderUpdate::kRebaselined);
  const double x = odo.pose().x;
  EXPECT_EQ(odo.update(1.05, 500030, 500030, kTpr), EncoderUpdate::kUpdated);
  EXPECT_NEAR(odo.pose().x - x, 10 * 2.0 * M_PI * kRadius / kTpr, 1e-9);
}

TEST(EncoderOdometry, TimeJumpingBackResetsToOrigin) {
  EncoderOdometry odo{EncoderOdometryConfig{}};
  for (int i = 0; i <= 100; ++i) odo.update(10.0 + 0.01 * i, 10 * i, 12 * i, kTpr);
  ASSERT_GT(odo.pose().x, 0.1);
  // A looping bag: stamps restart, counters restart.
  EXPECT_EQ(odo.update(10.0, 0, 0, kTpr), EncoderUpdate::kTimeJumpedBack);
  EXPECT_DOUBLE_EQ(odo.pose().x, 0.0);
  EXPECT_DOUBLE_EQ(odo.pose().yaw, 0.0);
  EXPECT_EQ(odo.update(10.01, 10, 12, kTpr), EncoderUpdate::kUpdated);
  EXPECT_GT(odo.pose().x, 0.0);
  EXPECT_LT(odo.pose().x, 0.01);
}

// Readings swapped in transit: the older one is ignored, and since the counters are
// cumulative the next reading carries its motion; the pose is as if it never came.
TEST(EncoderOdometry, ReadingsOutOfOrderAreIgnoredNotAReset) {
  EncoderOdometry in_order{EncoderOdometryConfig{}}, swapped{EncoderOdometryConfig{}};
  for (int i = 0; i <= 100; ++i) in_order.update(10.0 + 0.01 * i, 10 * i, 12 * i, kTpr);
  swapped.update(10.0, 0, 0, kTpr);
  for (int i = 1; i < 100; i += 2) {  // i + 1 first, then i
    EXPECT_EQ(swapped.update(10.0 + 0.01 * (i + 1), 10 * (i + 1), 12 * (i + 1), kTpr), EncoderUpdate::kUpdated);
    EXPECT_EQ(swapped.update(10.0 + 0.01 * i, 10 * i, 12 * i, kTpr), EncoderUpdate::kOutOfOrder);
  }
  EXPECT_NEAR(swapped.pose().x, in_order.pose().x, 1e-9);
  EXPECT_NEAR(swapped.pose().y, in_order.pose().y, 1e-9);
  EXPECT_NEAR(swapped.pose().yaw, in_order.pose().yaw, 1e-12);
  // Just beyond max_reorder_s it is a jump back in time again.
  EXPECT_EQ(swapped.update(11.0 - 0.5 - 1e-3, 0, 0, kTpr), EncoderUpdate::kTimeJumpedBack);
}

TEST(EncoderOdometry, AStaticCounterWhileTheOtherRollsIsReported) {
  EncoderOdometryConfig cfg;
  cfg.stuck_wheel_travel_m = 0.3;
  EncoderOdometry odo{cfg};
  const double metres_per_tick = 2.0 * M_PI * cfg.wheel_radius_m / kTpr;
  const int step = 20;  // ticks per reading of the moving wheel
  int left = 0, right = 0, i = 0;
  auto feed = [&](int dl, int dr) { left += dl, right += dr; return odo.update(1.0 + 0.01 * i++, left, right, kTpr); };
  for (int k = 0; k < 50; ++k) feed(step, step);  // driving straight: both counters move
  EXPECT_STREQ(odo.stuckWheel(), "");
  const int readings_to_report = static_cast<int>(std::ceil(0.3 / (step * metres_per_tick)));
  for (int k = 1; k < readings_to_report; ++k) {
    feed(0, step);
    EXPECT_STREQ(odo.stuckWheel(), "") << k;
  }
  feed(0, step);
  EXPECT_STREQ(odo.stuckWheel(), "left");
  EXPECT_GE(odo.stuckWheelTravel(), 0.3);
  feed(1, step);  // one tick is enough: the counter lives
  EXPECT_STREQ(odo.stuckWheel(), "");
  for (int k = 0; k < 2 * readings_to_report; ++k) feed(step, 0);
  EXPECT_STREQ(odo.stuckWheel(), "right");
  for (int k = 0; k < 200; ++k) feed(0, 0);  // standing still: nothing rolls, nothing reported anew
  EXPECT_STREQ(odo.stuckWheel(), "right") << "the right counter has still not moved";
  cfg.stuck_wheel_travel_m = 0.0;
  EncoderOdometry unchecked{cfg};
  for (int k = 0; k < 500; ++k) unchecked.update(1.0 + 0.01 * k, 0, k * step, kTpr);
  EXPECT_STREQ(unchecked.stuckWheel(), "");
  cfg.stuck_wheel_travel_m = -1.0;
  EXPECT_NE(cfg.validate().find("stuck_wheel_travel"), std::string::npos);
}

TEST(EncoderOdometry, DuplicateStampIgnored) {
  EncoderOdometry odo{EncoderOdometryConfig{}};
  odo.update(1.0, 0, 0, kTpr);
  EXPECT_EQ(odo.update(1.0, 10, 10, kTpr), EncoderUpdate::kDuplicateStamp);
  EXPECT_DOUBLE_EQ(odo.pose().x, 0.0);
}

TEST(EncoderOdometry, ConfigValidationNamesTheParameter) {
  EXPECT_EQ(EncoderOdometryConfig{}.validate(), "");
  test::expectProblemsName(EncoderOdometryConfig{}, test::KeyAt::kAnywhere, {
      {"wheelbase", [](auto& c) { c.wheelbase_m = -1.0; }},
      {"counter_bits", [](auto& c) { c.counter_bits = 64; }},
      {"wheel_radius", [](auto& c) { c.wheel_radius_m = std::nan(""); }},
  });
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
