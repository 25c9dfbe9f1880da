// IncrementEkf's covariance matching (adaptive_noise): the innovations set the level of W and V.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

using namespace wheelchair_nav;

namespace {

/// 1 cm straight ahead by the encoders.
Vector6d forwardStep() {
  Vector6d encoder = Vector6d::Zero();
  encoder[kIncX] = 0.01;
  return encoder;
}

/// A registration passing the quality gates, its increment the encoder's plus a draw from
/// the covariance `draw` factors (six normal samples from `rng`, in axis order).
IcpMeasurement noisyRegistration(const Vector6d& encoder, const Eigen::LLT<Matrix6d>& draw, std::mt19937_64& rng) {
  std::normal_distribution<double> n01;
  Vector6d noise;
  for (int k = 0; k < 6; ++k) noise[k] = n01(rng);
  IcpMeasurement icp;
  icp.converged = true;
  icp.inlier_ratio = 0.9;
  icp.fitness = 1e-5;
  icp.increment = encoder + Vector6d(draw.matrixL() * noise);
  return icp;
}

/// Innovations drawn with `true_factor` times the configured S = W + V (full rank, translation).
double meanNisPerDof(bool adaptive, double true_factor, double* last_scale, int* rejected) {
  IncrementEkfConfig config;
  config.adaptive_noise = adaptive;
  config.encoder_suspect_after = 0;
  IncrementEkf ekf(config);
  const Matrix6d S = config.covariances.encoder_translation + config.covariances.icp_translation;
  const Eigen::LLT<Matrix6d> llt(true_factor * S);
  std::mt19937_64 rng(7);
  double sum = 0;
  int used = 0;
  *rejected = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vector6d encoder = forwardStep();
    const IcpMeasurement icp = noisyRegistration(encoder, llt, rng);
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

/// Registrations alternating between full-rank views, drawn with the configured S, and
/// floor-only views (the height, roll and pitch constrained), drawn with `floor_factor` times it.
struct RankLevels {
  double nis_full = 0, nis_floor = 0, scale_full = 0, scale_floor = 0;
};
RankLevels levelsByRank(double floor_factor, int floor_views) {
  IncrementEkfConfig config;
  config.adaptive_noise = true;
  config.encoder_suspect_after = 0;
  IncrementEkf ekf(config);
  const Matrix6d S = config.covariances.encoder_translation + config.covariances.icp_translation;
  const Eigen::LLT<Matrix6d> full(S), floor(floor_factor * S);
  Matrix6d floor_information = Matrix6d::Zero();
  for (int i : {kIncZ, kIncRoll, kIncPitch}) floor_information(i, i) = 1.0;
  std::mt19937_64 rng(11);
  RankLevels out;
  int n_full = 0, n_floor = 0;
  for (int i = 0; i < 2000; ++i) {
    const bool is_floor = i % 2 == 1 && i / 2 < floor_views;
    if (i % 2 == 1 && !is_floor) continue;
    const Vector6d encoder = forwardStep();
    IcpMeasurement icp = noisyRegistration(encoder, is_floor ? floor : full, rng);
    icp.has_information = is_floor;
    icp.information = is_floor ? floor_information : Matrix6d::Zero();
    const FusionResult r = ekf.fuse(encoder, icp);
    if (i < 1000 || !r.icp_used) continue;  // the adaptation's warm-up; the gate's rejections
    (is_floor ? out.nis_floor : out.nis_full) += r.mahalanobis2 / r.constrained_directions;
    ++(is_floor ? n_floor : n_full);
  }
  out.nis_full /= std::max(n_full, 1);
  out.nis_floor /= std::max(n_floor, 1);
  out.scale_full = ekf.noiseScaleFor(MotionType::kTranslation);
  out.scale_floor = ekf.noiseScaleFor(MotionType::kTranslation, 3);
  return out;
}

TEST(IncrementEkfAdaptiveNoise, EachRankFindsItsOwnLevel) {
  // Floor-only views 10x less noisy than their covariances say: their own level is found and
  // both kinds of view are consistent, the full-rank level untouched by them.
  const RankLevels both = levelsByRank(0.1, 1000);
  EXPECT_NEAR(both.scale_floor, 0.1, 0.02);
  EXPECT_NEAR(both.scale_full, 1.0, 0.15);
  EXPECT_NEAR(both.nis_floor, 1.0, 0.2);
  EXPECT_NEAR(both.nis_full, 1.0, 0.15);
  // Too few floor-only views for a level of their own: they take the full rank's.
  const RankLevels few = levelsByRank(0.1, 10);
  EXPECT_DOUBLE_EQ(few.scale_floor, few.scale_full);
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
