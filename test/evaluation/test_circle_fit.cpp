// fitCircleCentre: the centre of a round obstacle from the arc a camera saw of it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "wheelchair_nav/evaluation/circle_fit.hpp"

namespace wheelchair_nav {
namespace {

TEST(CircleFit, FindsTheCentreFromTheNearArcWithNoise) {
  const Eigen::Vector2d centre(-1.25, 1.25), viewpoint(0.0, 0.0);
  const double r = 0.25;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector2d> arc;
  // The quarter facing the viewpoint (the camera at the origin sees the side towards it).
  const double facing = std::atan2(viewpoint.y() - centre.y(), viewpoint.x() - centre.x());
  for (double a = facing - 0.8; a <= facing + 0.8; a += 0.05)
    arc.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)) + Eigen::Vector2d(noise(rng), noise(rng)));
  const Eigen::Vector2d fitted = fitCircleCentre(arc, r, viewpoint);
  EXPECT_LT((fitted - centre).norm(), 0.02);
  // The centroid of the arc alone would be off by most of the radius.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : arc) centroid += p;
  centroid /= static_cast<double>(arc.size());
  EXPECT_GT((centroid - centre).norm(), 0.15);
}

TEST(CircleFit, NeedsThreePoints) {
  EXPECT_THROW(fitCircleCentre({{0, 0}, {1, 0}}, 0.5, {0, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
