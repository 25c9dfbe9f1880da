// IncrementEkf's covariance matching (adaptive_noise): the innovations set the level of W and V.
#include <gtest/gtest.h>

#include <random>

#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

using namespace wheelchair_nav;

namespace {

/// Innovations drawn with `true_factor` times the configured S = W + V (full rank, translation).
double meanNisPerDof(bool adaptive, double true_factor, double* last_scale, int* rejected) {
  IncrementEkfConfig config;
  config.adaptive_noise = adaptive;
  config.encoder_suspect_after = 0;
  IncrementEkf ekf(config);
  const Matrix6d S = config.covariances.encoder_translation + config.covariances.icp_translation;
  const Eigen::LLT<Matrix6d> llt(true_factor * S);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  double sum = 0;
  int used = 0;
  *rejected = 0;
  for (int i = 0; i < 1000; ++i) {
    Vector6d encoder = Vector6d::Zero();
    encoder[kIncX] = 0.01;
    Vector6d noise;
    for (int k = 0; k < 6; ++k) noise[k] = n01(rng);
    IcpMeasurement icp;
    icp.converged = true;
    icp.inlier_ratio = 0.9;
    icp.fitness = 1e-5;
    icp.increment = encoder + Vector6d(llt.matrixL() * noise);
    const FusionResult r = ekf.fuse(encoder, icp);
    *last_scale = r.noise_scale;
    if (i < 300) continue;  // the adaptation's warm-up
    if (!r.icp_used) {
      ++*rejected;
      continue;
    }
    sum += r.mahalanobis2 / r.constrained_directions;
    ++used;
  }
  return sum / used;
}

}  // namespace

TEST(IncrementEkfAdaptiveNoise, InnovationsSetTheLevel) {
  double scale = 0;
  int rejected = 0;
  // Covariances 4x too small: without adaptation the gate rejects many, and NIS per dof of the
  // rest (cut at the gate) is still over 2.
  EXPECT_GT(meanNisPerDof(false, 4.0, &scale, &rejected), 2.0);
  EXPECT_GT(rejected, 50);
  EXPECT_DOUBLE_EQ(scale, 1.0);
  // With it, the scale finds the factor and NIS per dof is about 1; the 0.999 gate rejects ~0.1 %.
  const double nis = meanNisPerDof(true, 4.0, &scale, &rejected);
  EXPECT_NEAR(nis, 1.0, 0.15);
  EXPECT_NEAR(scale, 4.0, 0.8);
  EXPECT_LT(rejected, 10);
  // Too large covariances are found as well.
  EXPECT_NEAR(meanNisPerDof(true, 0.1, &scale, &rejected), 1.0, 0.15);
  EXPECT_NEAR(scale, 0.1, 0.02);
}

TEST(IncrementEkfAdaptiveNoise, GainIsUnchanged) {
  // W and V scale alike: the fused increment is the same with and without the adaptation.
  IncrementEkfConfig plain, adaptive;
  adaptive.adaptive_noise = true;
  adaptive.adaptive_min_samples = 1;
  IncrementEkf a(plain), b(adaptive);
  Vector6d encoder = Vector6d::Zero();
  encoder[kIncX] = 0.01;
  IcpMeasurement icp;
  icp.converged = true;
  icp.inlier_ratio = 0.9;
  icp.fitness = 1e-5;
  icp.increment = encoder;
  icp.increment[kIncX] += 2e-4;
  icp.increment[kIncYaw] += 1e-4;
  for (int i = 0; i < 5; ++i) b.fuse(encoder, icp);  // b's scale is now far from 1
  const FusionResult ra = a.fuse(encoder, icp), rb = b.fuse(encoder, icp);
  ASSERT_TRUE(ra.icp_used && rb.icp_used);
  EXPECT_NE(rb.noise_scale, 1.0);
  EXPECT_LT((ra.increment - rb.increment).norm(), 1e-12);
  EXPECT_NEAR(rb.covariance.trace() / ra.covariance.trace(), rb.noise_scale, 1e-6 * rb.noise_scale);
}

TEST(IncrementEkfAdaptiveNoise, BadParametersAreNamed) {
  IncrementEkfConfig c;
  c.adaptive_window = 0;
  EXPECT_NE(c.validate().find("adaptive_window"), std::string::npos);
  c = IncrementEkfConfig();
  c.adaptive_min_samples = 1000;
  EXPECT_NE(c.validate().find("adaptive_min_samples"), std::string::npos);
  c = IncrementEkfConfig();
  c.adaptive_max_scale = 0.5;
  EXPECT_NE(c.validate().find("adaptive_max_scale"), std::string::npos);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
