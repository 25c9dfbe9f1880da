#include <gtest/gtest.h>

#include <cmath>

#include "wheelchair_nav/evaluation/registration_benchmark.hpp"

namespace wheelchair_nav {
namespace {

/// Five frames 0.1 m apart along x (clouds empty: chainPriors needs only their count).
RegistrationFrames straightFrames(double prior_scale) {
  RegistrationFrames frames;
  for (int i = 0; i < 5; ++i) {
    frames.clouds.push_back(pcl::PointCloud<pcl::PointXYZ>::Ptr(new pcl::PointCloud<pcl::PointXYZ>));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().x() = 0.1 * i;
    frames.T_world_camera.push_back(T);
    Eigen::Isometry3d prior = Eigen::Isometry3d::Identity();
    if (i > 0) prior.translation().x() = 0.1 * prior_scale;
    frames.priors.push_back(prior);
  }
  return frames;
}

TEST(RegistrationBenchmark, ExactPriorsDoNotDrift) {
  const RegistrationStats stats = chainPriors(straightFrames(1.0));
  EXPECT_EQ(stats.name, "prior");
  EXPECT_NEAR(stats.path_m, 0.4, 1e-12);
  EXPECT_NEAR(stats.end_drift_mm, 0.0, 1e-9);
  EXPECT_NEAR(stats.end_drift_deg, 0.0, 1e-9);
  EXPECT_EQ(stats.failures, 0);
}

TEST(RegistrationBenchmark, ScaledPriorsDriftByTheScale) {
  const RegistrationStats stats = chainPriors(straightFrames(1.05));
  EXPECT_NEAR(stats.end_drift_mm, 20.0, 1e-9);  // 5 % of 0.4 m
  EXPECT_NEAR(stats.drift_pct, 5.0, 1e-9);
}

TEST(RegistrationBenchmark, TooFewTumFramesAreRefused) {
  EXPECT_THROW(readTumRegistrationFrames("/nonexistent/tum", CameraIntrinsics{}, std::nullopt), std::runtime_error);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
