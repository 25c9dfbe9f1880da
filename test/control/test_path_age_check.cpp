// pathAgeProblem: the controller refuses paths from before it started, too old, or from the
// future; a path without a stamp (0) is refused: its age cannot be told.
#include <gtest/gtest.h>

#include "wheelchair_nav/control/path_age_check.hpp"

namespace wheelchair_nav {
namespace {

TEST(PathAgeCheck, AFreshPathMayBeDriven) {
  EXPECT_EQ(pathAgeProblem(100.0, 99.9, 50.0, PathAgeConfig{}), "");
  EXPECT_EQ(pathAgeProblem(100.0, 100.0, 100.0, PathAgeConfig{}), "") << "stamped as the controller started";
}

TEST(PathAgeCheck, AnUnstampedPathIsRefused) {
  // A latched unstamped path would be replayed to a restarted controller.
  const std::string why = pathAgeProblem(100.0, 0.0, 50.0, PathAgeConfig{});
  EXPECT_NE(why.find("unstamped path (header.stamp 0)"), std::string::npos) << why;
  EXPECT_NE(why.find("rostopic pub -s"), std::string::npos) << "says how to stamp it: " << why;
  EXPECT_NE(pathAgeProblem(0.0, 0.0, 0.0, PathAgeConfig{}), "") << "no clock yet either";
}

TEST(PathAgeCheck, APathFromBeforeTheControllerStartedIsRefused) {
  const std::string why = pathAgeProblem(100.0, 99.5, 99.8, PathAgeConfig{});
  EXPECT_NE(why.find("before the controller started"), std::string::npos) << why;
}

TEST(PathAgeCheck, AnOldPathIsRefused) {
  const std::string why = pathAgeProblem(100.0, 97.0, 50.0, PathAgeConfig{});
  EXPECT_NE(why.find("3.000 s old"), std::string::npos) << why;
  EXPECT_EQ(pathAgeProblem(100.0, 97.0, 50.0, PathAgeConfig{5.0}), "");
}

TEST(PathAgeCheck, APathFromTheFutureIsRefused) {
  const std::string why = pathAgeProblem(100.0, 101.0, 50.0, PathAgeConfig{});
  EXPECT_NE(why.find("in the future"), std::string::npos) << why;
  EXPECT_EQ(pathAgeProblem(100.0, 100.01, 50.0, PathAgeConfig{}), "") << "within the freshness rule's tolerance";
}

TEST(PathAgeCheck, ConfigIsChecked) {
  EXPECT_EQ(PathAgeConfig{}.validate(), "");
  EXPECT_NE(PathAgeConfig{0.0}.validate(), "");
  EXPECT_NE(PathAgeConfig{NAN}.validate(), "");
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
