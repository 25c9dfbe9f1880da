// A simulated sensor's driver clock (issue 23, 1): the stamp a driver puts on a sample, and
// when it arrives: latency applied, jitter within its bounds and reproducible per seed,
// drops and late samples at their rates, the clock offset applied, and zero options giving
// exactly the sample's instant.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wheelchair_nav/simulation/sensor_clock.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kPeriod = 1.0 / 30.0;  // the simulated Kinects' frame period

std::vector<SensorClock::Sample> run(SensorClock clock, int n, double period = kPeriod) {
  std::vector<SensorClock::Sample> out;
  for (int i = 0; i < n; ++i) out.push_back(clock.sample(1.0 + i * period));
  return out;
}

TEST(SensorClock, ZeroOptionsGiveTheExactInstant) {
  const SensorClockParams none;
  EXPECT_TRUE(none.exact());
  SensorClock clock(none, 7);
  for (int i = 0; i < 1000; ++i) {
    const double t = 1.0 + i * kPeriod;
    const SensorClock::Sample s = clock.sample(t);
    EXPECT_TRUE(s.delivered);
    EXPECT_FALSE(s.late);
    EXPECT_EQ(s.stamp, t);  // bit for bit
    EXPECT_EQ(s.arrival, t);
  }
}

TEST(SensorClock, LatencyDelaysTheStampAndTheArrival) {
  SensorClockParams p;
  p.latency = 0.05;
  EXPECT_FALSE(p.exact());
  SensorClock clock(p, 1);
  for (int i = 0; i < 100; ++i) {
    const double t = 1.0 + i * kPeriod;
    const SensorClock::Sample s = clock.sample(t);
    ASSERT_TRUE(s.delivered);
    EXPECT_NEAR(s.stamp, t + 0.05, 1e-12);
    EXPECT_NEAR(s.arrival, t + 0.05, 1e-12);
  }
}

TEST(SensorClock, JitterWithinThreeSigmaWithItsSpreadAndReproduciblePerSeed) {
  SensorClockParams p;
  p.latency = 0.03;
  p.jitter = 0.003;
  const std::vector<SensorClock::Sample> a = run(SensorClock(p, 5), 5000);
  const std::vector<SensorClock::Sample> b = run(SensorClock(p, 5), 5000);
  const std::vector<SensorClock::Sample> c = run(SensorClock(p, 6), 5000);
  double sum = 0.0, sum2 = 0.0, max_abs = 0.0;
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double t = 1.0 + i * kPeriod;
    EXPECT_EQ(a[i].stamp, b[i].stamp) << i;  // the same seed, the same stamps
    differ += a[i].stamp != c[i].stamp;
    EXPECT_NEAR(a[i].arrival, t + 0.03, 1e-12);  // jitter is on the stamp; the frame arrives on time
    const double j = a[i].stamp - a[i].arrival;
    EXPECT_LE(std::abs(j), 3.0 * 0.003 + 1e-12) << i;
    sum += j, sum2 += j * j;
    max_abs = std::max(max_abs, std::abs(j));
    if (i > 0) {
      EXPECT_GT(a[i].stamp, a[i - 1].stamp);
    }
  }
  const double mean = sum / a.size(), sigma = std::sqrt(sum2 / a.size() - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0003);
  EXPECT_NEAR(sigma, 0.003, 0.0003);  // about the given sigma (cut at 3 sigma: 0.987 of it)
  EXPECT_GT(max_abs, 2.0 * 0.003);
  EXPECT_GT(differ, 4900);  // another seed, other stamps
}

TEST(SensorClock, StampsStayIncreasingWhenTheJitterExceedsHalfThePeriod) {
  SensorClockParams p;
  p.jitter = 0.004;  // 3 sigma 12 ms > half of a 10 ms encoder period
  const std::vector<SensorClock::Sample> s = run(SensorClock(p, 3), 20000, 0.01);
  for (size_t i = 1; i < s.size(); ++i) ASSERT_GT(s[i].stamp, s[i - 1].stamp) << i;
}

TEST(SensorClock, DropsAtTheGivenRate) {
  SensorClockParams p;
  p.drop_probability = 0.05;
  const std::vector<SensorClock::Sample> s = run(SensorClock(p, 11), 20000);
  int dropped = 0;
  for (const SensorClock::Sample& x : s) dropped += !x.delivered;
  EXPECT_NEAR(dropped / 20000.0, 0.05, 0.006);  // about 7 sigma of the binomial's spread
  const std::vector<SensorClock::Sample> again = run(SensorClock(p, 11), 20000);
  for (size_t i = 0; i < s.size(); ++i) ASSERT_EQ(s[i].delivered, again[i].delivered) << i;
}

TEST(SensorClock, LateSamplesArriveLaterAndInOrder) {
  SensorClockParams p;
  p.latency = 0.04;
  p.late_probability = 0.1;
  p.late_delay = 0.1;  // three frame periods
  const std::vector<SensorClock::Sample> s = run(SensorClock(p, 2), 10000);
  int late = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = 1.0 + i * kPeriod;
    ASSERT_TRUE(s[i].delivered);
    late += s[i].late;
    if (s[i].late) {
      EXPECT_NEAR(s[i].arrival, t + 0.14, 1e-12);
    }
    EXPECT_GE(s[i].arrival, t + 0.04 - 1e-12);
    EXPECT_NEAR(s[i].stamp, s[i].arrival, 1e-12);  // stamped on arrival
    // In order, as a USB stream delivers them: a frame after a late one waits for it.
    if (i > 0) {
      EXPECT_GE(s[i].arrival, s[i - 1].arrival);
    }
  }
  EXPECT_NEAR(late / 10000.0, 0.1, 0.012);
}

TEST(SensorClock, TheClockOffsetShiftsTheStampNotTheArrival) {
  SensorClockParams p;
  p.latency = 0.02;
  p.offset = -0.015;  // the sensor's computer 15 ms behind
  SensorClock clock(p, 1);
  const SensorClock::Sample s = clock.sample(2.0);
  EXPECT_NEAR(s.stamp, 2.0 + 0.02 - 0.015, 1e-12);
  EXPECT_NEAR(s.arrival, 2.02, 1e-12);
  SensorClockParams only_offset;
  only_offset.offset = 0.25;
  EXPECT_FALSE(only_offset.exact());
  EXPECT_NEAR(SensorClock(only_offset, 1).sample(3.0).stamp, 3.25, 1e-12);
}

TEST(SensorClock, AbsurdParametersAreNamed) {
  const auto problem = [](void (*set)(SensorClockParams&)) {
    SensorClockParams p;
    set(p);
    return p.validate();
  };
  EXPECT_EQ(SensorClockParams().validate(), "");
  EXPECT_NE(problem([](SensorClockParams& p) { p.latency = -0.01; }).find("latency"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.latency = 5.0; }).find("latency"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.jitter = NAN; }).find("jitter"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.drop_probability = 1.0; }).find("drop_probability"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.late_probability = -0.1; }).find("late_probability"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.late_delay = 2.0; }).find("late_delay"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.offset = INFINITY; }).find("offset"), std::string::npos);
  EXPECT_NE(problem([](SensorClockParams& p) { p.offset = -0.6; }).find("offset"), std::string::npos);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
