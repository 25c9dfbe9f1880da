#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/planning/path_headings.hpp"

namespace wheelchair_nav {
namespace {

using Points = std::vector<Eigen::Vector2d>;

TEST(PathHeadings, EachPoseFacesTheNextAndTheLastTheGoalHeading) {
  const Points path{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<double> yaws = pathHeadings(path, 0.25, 1.0);
  ASSERT_EQ(yaws.size(), 4u);
  EXPECT_NEAR(yaws[0], 0.0, 1e-12);
  EXPECT_NEAR(yaws[1], M_PI / 2, 1e-12);
  EXPECT_NEAR(yaws[2], M_PI, 1e-12);
  EXPECT_NEAR(yaws[3], 0.25, 1e-12);
}

TEST(PathHeadings, WithoutAGoalHeadingTheLastKeepsTheArrivalDirection) {
  const std::vector<double> yaws = pathHeadings({{0, 0}, {1, 1}, {1, 2}}, NAN, 0.0);
  ASSERT_EQ(yaws.size(), 3u);
  EXPECT_NEAR(yaws[0], M_PI / 4, 1e-12);
  EXPECT_NEAR(yaws[2], M_PI / 2, 1e-12);
}

TEST(PathHeadings, RepeatedWaypointsTakeTheNeighbouringSegmentsHeading) {
  // Leading repeats take the first real segment's heading, later ones the previous segment's.
  const std::vector<double> yaws = pathHeadings({{0, 0}, {0, 0}, {0, -1}, {0, -1}, {1, -1}}, NAN, 2.0);
  ASSERT_EQ(yaws.size(), 5u);
  EXPECT_NEAR(yaws[0], -M_PI / 2, 1e-12);
  EXPECT_NEAR(yaws[1], -M_PI / 2, 1e-12);
  EXPECT_NEAR(yaws[2], -M_PI / 2, 1e-12);
  EXPECT_NEAR(yaws[3], 0.0, 1e-12);
  EXPECT_NEAR(yaws[4], 0.0, 1e-12);
}

TEST(PathHeadings, NoSegmentGivesTheGoalHeadingElseTheStartHeading) {
  EXPECT_EQ(pathHeadings({}, 1.0, 2.0).size(), 0u);
  EXPECT_NEAR(pathHeadings({{3, 3}}, 1.0, 2.0)[0], 1.0, 1e-12);
  EXPECT_NEAR(pathHeadings({{3, 3}, {3, 3}}, NAN, 2.0)[1], 2.0, 1e-12);
  EXPECT_NEAR(pathHeadings({{3, 3}}, NAN, NAN)[0], 0.0, 1e-12);
}

TEST(PathHeadings, HeadingsAreWrappedAndFinite) {
  const std::vector<double> yaws = pathHeadings({{0, 0}, {-1, 0}, {-2, 0}}, 3 * M_PI, 0.0);
  for (double yaw : yaws) {
    EXPECT_TRUE(std::isfinite(yaw));
    EXPECT_GT(yaw, -M_PI);
    EXPECT_LE(yaw, M_PI);
  }
  EXPECT_NEAR(yaws[0], M_PI, 1e-12);
  EXPECT_NEAR(yaws[2], M_PI, 1e-12);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
