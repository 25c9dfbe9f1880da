// obstacleDistanceAhead: what in the obstacle Kinect's view stops the chair.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "validation_expectations.hpp"
#include "wheelchair_nav/control/obstacle_stop.hpp"

namespace wheelchair_nav {
namespace {

/// A 20 x 20 patch of points of a wall facing the chair at x, spanning |y| <= 0.3, z 0.2-1.0.
std::vector<Eigen::Vector3f> wallAt(float x, float y_offset = 0.0f) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) pts.emplace_back(x, y_offset - 0.3f + 0.03f * i, 0.2f + 0.04f * j);
  return pts;
}

TEST(ObstacleStop, MeasuresFromTheFootprintFront) {
  ObstacleStopConfig c;
  EXPECT_NEAR(obstacleDistanceAhead(wallAt(0.75f), c), 0.30, 1e-6);
  EXPECT_EQ(obstacleDistanceAhead(wallAt(1.5f), c), std::numeric_limits<double>::infinity());  // beyond stop_distance
}

TEST(ObstacleStop, IgnoresTheFloorThingsBesideTheCorridorAndStrayReturns) {
  ObstacleStopConfig c;
  std::vector<Eigen::Vector3f> floor;
  for (int i = 0; i < 400; ++i) floor.emplace_back(0.5f + 0.001f * i, 0.0f, 0.02f);
  EXPECT_TRUE(std::isinf(obstacleDistanceAhead(floor, c)));
  EXPECT_TRUE(std::isinf(obstacleDistanceAhead(wallAt(0.7f, 1.2f), c)));  // beside the chair's path
  std::vector<Eigen::Vector3f> stray(5, Eigen::Vector3f(0.6f, 0.0f, 0.5f));
  stray.emplace_back(std::nanf(""), 0.0f, 0.5f);
  EXPECT_TRUE(std::isinf(obstacleDistanceAhead(stray, c)));  // fewer than min_points
}

// A covered lens, a surface nearer than the Kinect's 0.5 m minimum, an empty or all-NaN cloud:
// no points in the corridor, but no view either. Such a cloud must not count as "nothing ahead".
TEST(ObstacleStop, ABlindCloudIsNotAView) {
  ObstacleStopConfig c;  // min_valid_fraction 0.1
  EXPECT_EQ(obstacleViewProblem(0, 0, c), "an empty cloud");
  EXPECT_EQ(obstacleViewProblem(0, 19200, c), "0% valid points (needs 10%): a blind or covered camera?");
  EXPECT_EQ(obstacleViewProblem(1000, 19200, c), "5% valid points (needs 10%): a blind or covered camera?");
  EXPECT_EQ(obstacleViewProblem(1920, 19200, c), "");
  EXPECT_EQ(obstacleViewProblem(19200, 19200, c), "");
  c.min_valid_fraction = 0.0;  // off: any non-empty cloud is a view
  EXPECT_EQ(obstacleViewProblem(0, 19200, c), "");
  EXPECT_EQ(obstacleViewProblem(0, 0, c), "an empty cloud");
}

TEST(ObstacleStop, CountsThePointsAStrideSamples) {
  EXPECT_EQ(stridedSampleCount(640, 480, 4), 160u * 120u);  // organised: every 4th pixel of every 4th row
  EXPECT_EQ(stridedSampleCount(641, 481, 4), 161u * 121u);
  EXPECT_EQ(stridedSampleCount(5000, 1, 4), 5000u);  // unorganised: every point
  EXPECT_EQ(stridedSampleCount(0, 0, 4), 0u);
}

TEST(ObstacleStop, ValidatesItsParameters) {
  EXPECT_EQ(ObstacleStopConfig{}.validate(), "");
  test::expectProblemsName(ObstacleStopConfig{}, test::KeyAt::kAnywhere, {
      {"stop_distance", [](auto& c) { c.stop_distance = -1.0; }},
      {"height_max", [](auto& c) { c.height_max = 0.0; }},
      {"min_valid_fraction", [](auto& c) { c.min_valid_fraction = 1.5; }},
      {"min_valid_fraction", [](auto& c) { c.min_valid_fraction = std::nan(""); }},
  });
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
