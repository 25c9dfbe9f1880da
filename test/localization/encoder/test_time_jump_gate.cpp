// TimeJumpGate: a lone late reading is dropped; a jump back confirmed by readings going on
// from it passes (and resets the odometry); small reorders pass to the odometry as before.
#include <gtest/gtest.h>

#include "wheelchair_nav/localization/encoder/time_jump_gate.hpp"

namespace wheelchair_nav {
namespace {

GatedEncoderReading at(double t) { return GatedEncoderReading{t, 0, static_cast<int64_t>(t * 100), static_cast<int64_t>(t * 100), 4096}; }

TEST(TimeJumpGate, InOrderAndSlightlyLateReadingsPass) {
  TimeJumpGate gate(0.5);
  EXPECT_EQ(gate.admit(at(10.0), 0.0).size(), 1u);  // the first, whatever the last stamp says
  EXPECT_EQ(gate.admit(at(10.1), 10.0).size(), 1u);
  EXPECT_EQ(gate.admit(at(9.7), 10.1).size(), 1u);  // 0.4 s late: the odometry's out of order
  EXPECT_FALSE(gate.holding());
}

TEST(TimeJumpGate, OneLateReadingIsDropped) {
  TimeJumpGate gate(0.5);
  gate.admit(at(10.0), 0.0);
  EXPECT_TRUE(gate.admit(at(9.4), 10.0).empty());  // 0.6 s late: held
  EXPECT_TRUE(gate.holding());
  const auto next = gate.admit(at(10.01), 10.0);  // in order again: the late one is dropped
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].t, 10.01);
  EXPECT_FALSE(gate.holding());
  EXPECT_EQ(gate.dropped(), 1u);
}

TEST(TimeJumpGate, AJumpBackGoingOnPassesWhole) {
  TimeJumpGate gate(0.5);
  gate.admit(at(102.0), 0.0);
  EXPECT_TRUE(gate.admit(at(100.0), 102.0).empty());
  EXPECT_TRUE(gate.admit(at(100.01), 102.0).empty());
  const auto released = gate.admit(at(100.02), 102.0);
  ASSERT_EQ(released.size(), TimeJumpGate::kConfirmations);
  EXPECT_EQ(released[0].t, 100.0);  // in order, from the first of the new timeline
  EXPECT_EQ(released[2].t, 100.02);
  EXPECT_EQ(gate.dropped(), 0u);
  EXPECT_EQ(gate.admit(at(100.03), 100.02).size(), 1u);  // then as usual
}

TEST(TimeJumpGate, LateReadingsNotGoingOnDoNotConfirm) {
  TimeJumpGate gate(0.5);
  gate.admit(at(10.0), 0.0);
  EXPECT_TRUE(gate.admit(at(9.0), 10.0).empty());
  EXPECT_TRUE(gate.admit(at(8.0), 10.0).empty());  // older than the held one: starts again
  EXPECT_TRUE(gate.admit(at(8.5), 10.0).empty());
  EXPECT_EQ(gate.dropped(), 1u);
  EXPECT_EQ(gate.admit(at(8.6), 10.0).size(), 3u);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
