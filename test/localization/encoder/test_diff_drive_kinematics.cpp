// The arc model (paper eq. 1/7) against fine numerical integration, its straight-line
// limit, and counter wrap-around.
#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"
#include "wheelchair_nav/localization/encoder/tick_counter.hpp"

namespace wheelchair_nav {
namespace {

// Constant wheel speeds integrated in many tiny Euler steps: the ground truth of an arc.
Pose2D integrateFinely(const Pose2D& start, double left, double right, double wheelbase, int steps = 200000) {
  Pose2D p = start;
  for (int i = 0; i < steps; ++i) {
    const double dl = left / steps, dr = right / steps;
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / wheelbase;
    p.x += ds * std::cos(p.yaw + 0.5 * dth);
    p.y += ds * std::sin(p.yaw + 0.5 * dth);
    p.yaw += dth;
  }
  p.yaw = normalizeAngle(p.yaw);
  return p;
}

TEST(ArcModel, MatchesFineIntegrationOnArcs) {
  const double wb = 0.56;
  const Pose2D start{1.0, -2.0, 0.7};
  for (const auto& [l, r] : {std::pair{0.30, 0.35}, {0.5, -0.5}, {-0.2, 0.1}, {1.0, 2.5}, {0.01, 0.0}}) {
    const Pose2D arc = integrateArc(start, l, r, wb);
    const Pose2D fine = integrateFinely(start, l, r, wb);
    EXPECT_NEAR(arc.x, fine.x, 1e-7) << l << " " << r;
    EXPECT_NEAR(arc.y, fine.y, 1e-7) << l << " " << r;
    EXPECT_NEAR(normalizeAngle(arc.yaw - fine.yaw), 0.0, 1e-9) << l << " " << r;
  }
}

TEST(ArcModel, PaperEquationOneLiterally) {
  // Eq. (1) as printed, with r = wb/2 (L+R)/(L-R): our implementation must agree off the limit.
  const double wb = 0.56, L = 0.21, R = 0.27, g = 0.4;
  const double r = wb / 2.0 * (L + R) / (L - R);
  const double dg = (R - L) / wb;
  const Pose2D expected{r * (std::sin(g) - std::sin(g + dg)), r * (std::cos(g + dg) - std::cos(g)), g + dg};
  const Pose2D got = integrateArc(Pose2D{0, 0, g}, L, R, wb);
  EXPECT_NEAR(got.x, expected.x, 1e-12);
  EXPECT_NEAR(got.y, expected.y, 1e-12);
  EXPECT_NEAR(got.yaw, expected.yaw, 1e-12);
}

TEST(ArcModel, StraightLineLimitIsExactAndContinuous) {
  const double wb = 0.56;
  const Pose2D straight = arcIncrement(0.4, 0.4, wb);
  EXPECT_DOUBLE_EQ(straight.x, 0.4);
  EXPECT_DOUBLE_EQ(straight.y, 0.0);
  EXPECT_DOUBLE_EQ(straight.yaw, 0.0);
  // Approaching the limit from both sides: no 0/0 blow-up, converges smoothly.
  for (double eps : {1e-3, 1e-6, 1e-9, 1e-12}) {
    for (double sign : {1.0, -1.0}) {
      const Pose2D p = arcIncrement(0.4, 0.4 + sign * eps, wb);
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
      const double d = 0.4 + 0.5 * sign * eps, a = sign * eps / wb;
      EXPECT_NEAR(p.x, d * (1.0 - a * a / 6.0), 1e-12);  // d sin(a)/a
      EXPECT_NEAR(p.y, d * a / 2.0, 1e-9);               // d (1 - cos a)/a
      EXPECT_NEAR(p.yaw, a, 1e-15);
    }
  }
}

TEST(ArcModel, RotationInPlaceDoesNotTranslate) {
  const Pose2D p = arcIncrement(-0.1, 0.1, 0.5);
  EXPECT_NEAR(p.x, 0.0, 1e-15);
  EXPECT_NEAR(p.y, 0.0, 1e-15);
  EXPECT_NEAR(p.yaw, 0.4, 1e-15);
}

TEST(TickCounter, DeltaAcrossWrapAround) {
  EXPECT_EQ(tickDelta(100, 130, 32), 30);
  EXPECT_EQ(tickDelta(130, 100, 32), -30);
  // int32 counters wrapping from INT32_MAX to INT32_MIN, as the message field carries them.
  EXPECT_EQ(tickDelta(INT32_MAX - 5, int64_t{INT32_MIN} + 4, 32), 10);
  EXPECT_EQ(tickDelta(int64_t{INT32_MIN} + 4, INT32_MAX - 5, 32), -10);
  // The same as unsigned 32-bit readings.
  EXPECT_EQ(tickDelta(4294967290LL, 3, 32), 9);
  // A 16-bit hardware counter.
  EXPECT_EQ(tickDelta(65530, 4, 16), 10);
  EXPECT_EQ(tickDelta(4, 65530, 16), -10);
  EXPECT_EQ(wrapTicks(65536 + 7, 16), 7);
  EXPECT_EQ(wrapTicks(-1, 16), 65535);
}

TEST(TickCounter, HalfRangeIsTheLimit) {
  EXPECT_EQ(tickDelta(0, 32767, 16), 32767);
  EXPECT_EQ(tickDelta(0, 32768, 16), -32768);  // ambiguous: read as backwards
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
