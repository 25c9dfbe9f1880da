#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/common/rolling_window.hpp"

namespace wheelchair_nav {
namespace {

TEST(RollingWindow, KeepsOnlyTheLastValues) {
  RollingWindow w(4);
  for (int i = 1; i <= 10; ++i) w.add(i);
  EXPECT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w.percentile(0.5), 8.0);   // of 7 8 9 10, nearest rank
  EXPECT_DOUBLE_EQ(w.percentile(1.0), 10.0);
  EXPECT_DOUBLE_EQ(w.percentile(0.01), 7.0);
}

TEST(RollingWindow, EmptyIsNaNAndZeroCapacityIsRefused) {
  RollingWindow w(3);
  EXPECT_TRUE(std::isnan(w.percentile(0.95)));
  w.add(1.0);
  w.clear();
  EXPECT_EQ(w.size(), 0u);
  EXPECT_THROW(RollingWindow{0}, std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
