// Lockstep: the simulator's wait for its consumers ends when every followed topic caught up,
// or at the timeout; topics without a publisher do not hold it up.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "wheelchair_nav/simulation/lockstep_gate.hpp"

namespace wheelchair_nav {
namespace {

const auto kAll = [](size_t) { return true; };

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(LockstepGate, WaitsForEveryFollower) {
  LockstepGate gate(2);
  gate.report(0, 5.0);
  EXPECT_FALSE(gate.waitFor(5.0, 0.05, kAll));  // follower 1 has reported nothing
  gate.report(1, 4.9999995);                    // within the 1 us tolerance
  EXPECT_TRUE(gate.waitFor(5.0, 0.05, kAll));
  EXPECT_FALSE(gate.waitFor(5.1, 0.05, kAll));
  gate.report(1, 3.0);  // an older stamp does not take it back
  EXPECT_TRUE(gate.waitFor(5.0, 0.05, kAll));
}

TEST(LockstepGate, IgnoresFollowersNotFollowed) {
  LockstepGate gate(2);
  gate.report(0, 2.0);
  EXPECT_TRUE(gate.waitFor(2.0, 0.05, [](size_t i) { return i == 0; }));
}

TEST(LockstepGate, WakesWhenTheLastOneReports) {
  LockstepGate gate(1);
  const auto start = std::chrono::steady_clock::now();
  std::thread consumer([&gate] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    gate.report(0, 7.0);
  });
  EXPECT_TRUE(gate.waitFor(7.0, 5.0, kAll));
  EXPECT_LT(secondsSince(start), 2.0);  // woken, not timed out
  consumer.join();
}

TEST(LockstepGate, TimesOut) {
  LockstepGate gate(1);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(gate.waitFor(1.0, 0.2, kAll));
  EXPECT_GE(secondsSince(start), 0.19);
}

TEST(LockstepGate, HeaderStamp) {
  // seq 7, stamp 12 s + 500000000 ns, then the rest of the message.
  std::vector<uint8_t> bytes = {7, 0, 0, 0, 12, 0, 0, 0, 0x00, 0x65, 0xcd, 0x1d, 1, 2};
  const std::optional<double> stamp = headerStamp("# a comment\n\nHeader header\nfloat64 x\n", bytes);
  ASSERT_TRUE(stamp.has_value());
  EXPECT_DOUBLE_EQ(*stamp, 12.5);
  EXPECT_FALSE(headerStamp("float64 x\nHeader header\n", bytes).has_value());
  EXPECT_FALSE(headerStamp("Header header\n", std::vector<uint8_t>(11, 0)).has_value());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
