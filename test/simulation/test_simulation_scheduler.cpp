// The simulator's schedule: each output on its own whole number of physics steps, a depth
// burst at three times the camera rate, sim time from 1 s.
#include <gtest/gtest.h>

#include "wheelchair_nav/simulation/simulation_scheduler.hpp"

namespace wheelchair_nav {
namespace {

int countDue(const SimulationScheduler& s, int64_t steps, bool burst, bool SimulationScheduler::Due::*output) {
  int n = 0;
  for (int64_t step = 0; step < steps; ++step) n += (s.due(step, burst).*output) ? 1 : 0;
  return n;
}

TEST(SimulationScheduler, OutputsAtTheirRatesOverOneSecond) {
  const SimulationScheduler s(SimulationRates{});  // 600 Hz physics
  EXPECT_DOUBLE_EQ(s.dt(), 1.0 / 600.0);
  EXPECT_EQ(countDue(s, 600, false, &SimulationScheduler::Due::clock), 200);
  EXPECT_EQ(countDue(s, 600, false, &SimulationScheduler::Due::encoders), 100);
  EXPECT_EQ(countDue(s, 600, false, &SimulationScheduler::Due::ground_truth), 120);
  EXPECT_EQ(countDue(s, 600, false, &SimulationScheduler::Due::camera), 30);
  // Everything fires at step 0: the first clock, reading and frame are at the start.
  const SimulationScheduler::Due first = s.due(0, false);
  EXPECT_TRUE(first.clock && first.encoders && first.ground_truth && first.camera);
}

TEST(SimulationScheduler, BurstTriplesTheFrameRate) {
  const SimulationScheduler s(SimulationRates{});
  EXPECT_EQ(countDue(s, 600, true, &SimulationScheduler::Due::camera), 100);  // every 20 / 3 = 6 steps
  EXPECT_EQ(countDue(s, 600, true, &SimulationScheduler::Due::encoders), 100);  // the rest unchanged
  // Two steps per frame: a burst is one frame per step, not zero (no rate exceeds the physics').
  const SimulationRates fast{60.0, 60.0, 60.0, 30.0, 60.0};
  EXPECT_EQ(countDue(SimulationScheduler(fast), 60, true, &SimulationScheduler::Due::camera), 60);
}

TEST(SimulationScheduler, RatesRoundToWholeSteps) {
  SimulationRates r;
  r.ground_truth = 130.0;  // 600 / 130 = 4.6: every 5th step
  EXPECT_EQ(SimulationScheduler(r).stepsPer(r.ground_truth), 5);
}

TEST(SimulationScheduler, TimesFromTheStart) {
  const SimulationScheduler s(SimulationRates{});
  EXPECT_DOUBLE_EQ(s.physicsTime(0), SimulationScheduler::kStartTime);
  EXPECT_DOUBLE_EQ(s.physicsTime(600), SimulationScheduler::kStartTime + 1.0);
  EXPECT_DOUBLE_EQ(s.wallDeadline(0, 1.0), 1.0 / 600.0);
  EXPECT_DOUBLE_EQ(s.wallDeadline(599, 2.0), 0.5);  // twice as fast as real time
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
