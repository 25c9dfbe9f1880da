#include <gtest/gtest.h>

#include <limits>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

TEST(StampFreshness, OldAndFutureStampsAreStale) {
  const StampFreshness rule{0.5, 0.05};
  EXPECT_EQ(stampAge(10.0, 9.8, rule), StampAge::kFresh);
  EXPECT_EQ(stampAge(10.0, 10.0, rule), StampAge::kFresh);
  EXPECT_EQ(stampAge(10.0, 10.04, rule), StampAge::kFresh);
  EXPECT_EQ(stampAge(10.0, 9.4, rule), StampAge::kOld);
  EXPECT_EQ(stampAge(10.0, 15.0, rule), StampAge::kFuture);  // a reading stamped 5 s ahead
  EXPECT_EQ(stampAge(10.0, 10.06, rule), StampAge::kFuture);
  EXPECT_FALSE(isFresh(10.0, std::numeric_limits<double>::quiet_NaN(), rule));
  EXPECT_FALSE(isFresh(std::numeric_limits<double>::infinity(), 10.0, rule));
}

TEST(StampFreshness, StampedAheadOfTheClock) {
  EXPECT_FALSE(stampedAhead(10.0, 10.04, 0.05));
  EXPECT_FALSE(stampedAhead(10.0, 3.0, 0.05));  // old is not ahead
  EXPECT_TRUE(stampedAhead(10.0, 15.0, 0.05));
  EXPECT_TRUE(stampedAhead(10.0, std::numeric_limits<double>::quiet_NaN(), 0.05));
}

TEST(StampFreshness, ValidateNamesTheBadMember) {
  EXPECT_EQ(StampFreshness{}.validate(), "");
  EXPECT_EQ((StampFreshness{0.0, 0.05}.validate()), "timeout: must be finite and > 0");
  EXPECT_EQ((StampFreshness{0.5, -1.0}.validate()), "future_tolerance: must be finite and >= 0");
  EXPECT_EQ((StampFreshness{0.5, std::numeric_limits<double>::quiet_NaN()}.validate()),
            "future_tolerance: must be finite and >= 0");
}

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
