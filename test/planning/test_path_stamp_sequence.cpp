#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/planning/path_stamp_sequence.hpp"

namespace wheelchair_nav {
namespace {

constexpr int64_t kSecond = 1000000000;
constexpr int64_t kWall = 1700000000 * kSecond;  // a real chair's clock (use_sim_time false)

TEST(PathStampSequence, PlansCarryThePosesStampAndNoTwoPathsShareOne) {
  PathStampSequence stamps;
  EXPECT_EQ(stamps.stop(kWall), kWall) << "the first path, a stop: now";
  EXPECT_EQ(stamps.plan(kWall, kWall + 10), kWall + 1) << "the pose's stamp is the stop's: 1 ns after it";
  EXPECT_EQ(stamps.plan(kWall + kSecond, kWall + kSecond), kWall + kSecond) << "a later pose: its stamp";
  EXPECT_EQ(stamps.stop(kWall + kSecond), kWall + kSecond + 1);
  EXPECT_EQ(stamps.plan(kWall + kSecond, kWall + kSecond), kWall + kSecond + 2) << "the same pose again";
}

// A bag loop or a restarted simulator: the clock goes back 60 s. 1 ns after the last path
// would be 60 s in the future, a path the controller refuses: the sequence starts again.
TEST(PathStampSequence, StartsAgainFromNowWhenTheClockWentBack) {
  PathStampSequence stamps;
  stamps.plan(100 * kSecond, 100 * kSecond);
  EXPECT_FALSE(stamps.restarted());
  EXPECT_EQ(stamps.plan(40 * kSecond, 40 * kSecond + 5), 40 * kSecond) << "the plan after the jump: its pose's stamp";
  EXPECT_TRUE(stamps.restarted());
  EXPECT_EQ(stamps.stop(41 * kSecond), 40 * kSecond + 1) << "later paths count on from there";
  EXPECT_FALSE(stamps.restarted()) << "one jump, one restart";

  PathStampSequence stopped;
  stopped.plan(100 * kSecond, 100 * kSecond);
  EXPECT_EQ(stopped.stop(40 * kSecond), 40 * kSecond) << "a stop after the jump: now";
}

// A pose stamped a little ahead of now (within the controller's future tolerance, the freshness
// rule's): the clock did not go back, the next paths still count on from it.
TEST(PathStampSequence, APoseStampedALittleAheadIsNoClockJump) {
  const int64_t tolerance = std::llround(StampFreshness().future_tolerance * 1e9);
  PathStampSequence stamps;
  const int64_t ahead = kWall + 30000000;  // 30 ms ahead of now
  EXPECT_EQ(stamps.plan(ahead, kWall), ahead);
  EXPECT_EQ(stamps.stop(kWall + 1000), ahead + 1);
  EXPECT_FALSE(stamps.restarted());
  EXPECT_EQ(stamps.stop(ahead - tolerance + 1), ahead + 2) << "back by less than the tolerance: counts on";
  EXPECT_FALSE(stamps.restarted());
  EXPECT_EQ(stamps.stop(ahead - tolerance - 1), ahead - tolerance - 1) << "further back: started again";
  EXPECT_TRUE(stamps.restarted());
}

// A pose from a static chain (stamp 0) holds at any time: its plan is stamped now, not 1 ns
// after the last path (1 ns since 1970 at first, refused by the controller as from before it started).
TEST(PathStampSequence, APlanFromAStaticPoseIsStampedNow) {
  PathStampSequence stamps;
  EXPECT_EQ(stamps.plan(0, kWall), kWall);
  EXPECT_EQ(stamps.plan(0, kWall), kWall + 1) << "the same now again: still never repeated";
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
