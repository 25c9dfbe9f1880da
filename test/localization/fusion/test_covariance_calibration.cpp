#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "six_dof_vectors.hpp"
#include "throw_expectations.hpp"
#include "validation_expectations.hpp"
#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::vec6;

/// Covariance from standard deviations and one correlation between components i and j.
Matrix6d correlated(const Vector6d& sigma, int i, int j, double rho) {
  Matrix6d c = sigma.cwiseProduct(sigma).asDiagonal();
  c(i, j) = c(j, i) = rho * sigma[i] * sigma[j];
  return c;
}

/// Draws N(mean, C) with C possibly singular (zero rows for components without error).
class GaussianDraw {
 public:
  explicit GaussianDraw(const Matrix6d& C) {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(C);
    factor_ = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  Vector6d operator()(std::mt19937& rng) {
    Vector6d z;
    for (int i = 0; i < 6; ++i) z[i] = normal_(rng);
    return factor_ * z;
  }

 private:
  Matrix6d factor_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// The synthetic chair: what the calibration has to find.
struct SyntheticTruth {
  // Eq. 7 predicts z = roll = pitch = 0 like the planar truth: no encoder error there.
  Matrix6d encoder_translation = correlated(vec6(0.001, 0.0006, 0, 0, 0, 0.002), 1, 5, 0.4);
  Matrix6d encoder_rotation = correlated(vec6(0.002, 0.0015, 0, 0, 0, 0.008), 0, 5, -0.5);
  Matrix6d icp_translation = correlated(vec6(0.003, 0.002, 0.004, 0.003, 0.002, 0.0025), 0, 4, 0.3);
  Matrix6d icp_rotation = correlated(vec6(0.004, 0.003, 0.004, 0.003, 0.003, 0.003), 1, 5, 0.3);
  Vector6d encoder_rotation_bias = vec6(0, 0, 0, 0, 0, -0.004);  // casters: turns less than the wheels say
};

/// n translation and n rotation intervals, interleaved like a square loop's sides and corners.
std::vector<CalibrationSample> synthesise(const SyntheticTruth& truth, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GaussianDraw enc_t(truth.encoder_translation), enc_r(truth.encoder_rotation);
  GaussianDraw icp_t(truth.icp_translation), icp_r(truth.icp_rotation);
  std::vector<CalibrationSample> samples;
  for (int k = 0; k < 2 * n; ++k) {
    const bool rotation = (k / 50) % 2 == 1;
    CalibrationSample s;
    if (rotation) {
      // 40-60 mrad per frame turning in place: never taken for a translation despite 8 mrad noise.
      const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
      s.truth = vec6(0.0005 * (u(rng) - 0.5), 0.0005 * (u(rng) - 0.5), 0, 0, 0, sign * (0.04 + 0.02 * u(rng)));
      s.encoder = s.truth + truth.encoder_rotation_bias + enc_r(rng);
      s.icp = s.truth + icp_r(rng);
    } else {
      s.truth = vec6(0.012 + 0.008 * u(rng), 0.0002 * (u(rng) - 0.5), 0, 0, 0, 0.002 * (u(rng) - 0.5));
      s.encoder = s.truth + enc_t(rng);
      s.icp = s.truth + icp_t(rng);
    }
    samples.push_back(s);
  }
  return samples;
}

void expectCovarianceNear(const Matrix6d& estimated, const Matrix6d& truth, const Vector6d& floor,
                          const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (truth(i, i) == 0.0) {
      EXPECT_NEAR(estimated(i, i), floor[i], 1e-3 * floor[i]) << name << " component " << i << " (floored)";
      continue;
    }
    EXPECT_NEAR(estimated(i, i) / truth(i, i), 1.0, 0.1) << name << " component " << i;
    for (int j = 0; j < i; ++j) {
      if (truth(j, j) == 0.0) continue;
      const double rho_true = truth(i, j) / std::sqrt(truth(i, i) * truth(j, j));
      const double rho_est = estimated(i, j) / std::sqrt(estimated(i, i) * estimated(j, j));
      EXPECT_NEAR(rho_est, rho_true, 0.1) << name << " correlation " << i << "," << j;
    }
  }
}

}  // namespace

TEST(CovarianceCalibration, RecoversKnownCovariancesPerMotionType) {
  const SyntheticTruth truth;
  const int n = 3000;
  const std::vector<CalibrationSample> samples = synthesise(truth, n, 42);
  const CovarianceCalibrationOptions options;
  const CovarianceCalibration cal = calibrateMotionCovariances(samples, options);

  // Every interval lands in its own class: the split follows the motion.
  EXPECT_EQ(cal.encoder_translation.samples, n);
  EXPECT_EQ(cal.encoder_rotation.samples, n);
  EXPECT_EQ(cal.icp_translation.samples, n);
  EXPECT_EQ(cal.icp_rotation.samples, n);
  EXPECT_EQ(cal.skipped_nonfinite, 0);

  Vector6d floor;
  floor << Eigen::Vector3d::Constant(options.translation_variance_floor),
      Eigen::Vector3d::Constant(options.rotation_variance_floor);
  const MotionCovariances& c = cal.covariances;
  expectCovarianceNear(c.encoder_translation, truth.encoder_translation, floor, "encoder_translation");
  expectCovarianceNear(c.encoder_rotation, truth.encoder_rotation, floor, "encoder_rotation");
  expectCovarianceNear(c.icp_translation, truth.icp_translation, floor, "icp_translation");
  expectCovarianceNear(c.icp_rotation, truth.icp_rotation, floor, "icp_rotation");
  EXPECT_EQ(c.validate(), "");  // positive definite despite the error-free components

  // The translation and rotation matrices are not mixed: encoder yaw is 16x worse while turning.
  EXPECT_GT(c.encoder_rotation(5, 5), 10 * c.encoder_translation(5, 5));

  // The caster bias shows in the mean error and not in the covariance about it.
  const double yaw_se = std::sqrt(truth.encoder_rotation(5, 5) / n);
  EXPECT_NEAR(cal.encoder_rotation.mean_error[kIncYaw], -0.004, 4 * yaw_se);
  EXPECT_NEAR(cal.encoder_translation.mean_error[kIncYaw], 0.0, 4 * std::sqrt(truth.encoder_translation(5, 5) / n));
  EXPECT_NEAR(cal.icp_rotation.mean_error[kIncX], 0.0, 4 * std::sqrt(truth.icp_rotation(0, 0) / n));

  // The filter accepts the result as it is.
  IncrementEkfConfig config;
  config.covariances = c;
  EXPECT_EQ(config.validate(), "");
}

TEST(CovarianceCalibration, IncludeBiasCountsTheBiasAsNoise) {
  const SyntheticTruth truth;
  const std::vector<CalibrationSample> samples = synthesise(truth, 3000, 7);
  CovarianceCalibrationOptions options;
  options.include_bias = true;
  const CovarianceCalibration cal = calibrateMotionCovariances(samples, options);
  const double expected = truth.encoder_rotation(5, 5) + 0.004 * 0.004;  // sigma^2 + bias^2
  EXPECT_NEAR(cal.covariances.encoder_rotation(5, 5) / expected, 1.0, 0.1);
  const CovarianceCalibration about_mean = calibrateMotionCovariances(samples);
  EXPECT_GT(cal.covariances.encoder_rotation(5, 5), about_mean.covariances.encoder_rotation(5, 5) + 1e-5);
}

TEST(CovarianceCalibration, FailedRegistrationsAndNonFiniteSamples) {
  std::vector<CalibrationSample> samples = synthesise(SyntheticTruth(), 500, 3);
  int invalid_icp = 0;
  for (size_t k = 0; k < samples.size(); k += 10) {
    samples[k].icp_valid = false;
    samples[k].icp = Vector6d::Constant(kNaN);  // ignored: flagged invalid
    ++invalid_icp;
  }
  samples[1].encoder[kIncX] = kNaN;  // dropped entirely
  samples[3].icp[kIncYaw] = kNaN;    // its ICP part dropped
  const CovarianceCalibration cal = calibrateMotionCovariances(samples);
  EXPECT_EQ(cal.skipped_nonfinite, 2);
  EXPECT_EQ(cal.encoder_translation.samples + cal.encoder_rotation.samples, 1000 - 1);
  EXPECT_EQ(cal.icp_translation.samples + cal.icp_rotation.samples, 1000 - 1 - 1 - invalid_icp);
  EXPECT_EQ(cal.covariances.validate(), "");
}

TEST(CovarianceCalibration, TooFewSamplesNamesTheMatrix) {
  std::vector<CalibrationSample> samples = synthesise(SyntheticTruth(), 500, 5);
  // Drop all but 10 rotations.
  std::vector<CalibrationSample> few;
  int rotations = 0;
  MotionTypeRule rule;
  for (const CalibrationSample& s : samples) {
    if (rule.classify(s.encoder) == MotionType::kRotation && ++rotations > 10) continue;
    few.push_back(s);
  }
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { calibrateMotionCovariances(few); },
                                                        {"encoder_rotation", "10 samples"}))
      << "calibrating from 10 rotation samples";
  CovarianceCalibrationOptions lenient;
  lenient.min_samples = 10;
  EXPECT_NO_THROW(calibrateMotionCovariances(few, lenient));

  CovarianceCalibrationOptions bad;
  bad.min_samples = 1;
  EXPECT_THROW(calibrateMotionCovariances(samples, bad), std::invalid_argument);
  test::expectProblemsName(CovarianceCalibrationOptions{}, test::KeyAt::kStart, {
      {"rotation_variance_floor:", [](auto& c) { c.rotation_variance_floor = 0.0; }},
  });
  EXPECT_THROW(calibrateMotionCovariances({}), std::runtime_error);
}

TEST(CovarianceCalibration, FloorMakesRankDeficientErrorsPositiveDefinite) {
  // x and y errors perfectly correlated, everything else exact: rank 1.
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.002);
  std::vector<CalibrationSample> samples;
  for (int k = 0; k < 400; ++k) {
    CalibrationSample s;
    const bool rotation = k % 2;
    s.truth = rotation ? vec6(0, 0, 0, 0, 0, 0.05) : vec6(0.015, 0, 0, 0, 0, 0);
    const double e = n(rng);
    s.encoder = s.truth + vec6(e, e, 0, 0, 0, 0);
    s.icp = s.truth + vec6(0, 0, 0, 0, 0, e);
    samples.push_back(s);
  }
  const CovarianceCalibration cal = calibrateMotionCovariances(samples);
  EXPECT_EQ(cal.covariances.validate(), "");
  const Matrix6d& c = cal.covariances.encoder_translation;
  // The measured direction keeps its variance; the exact one gets the floor.
  EXPECT_NEAR(c(0, 0) / 4e-6, 1.0, 0.2);
  EXPECT_NEAR(c(0, 1) / c(0, 0), 1.0, 0.01);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(c);
  EXPECT_NEAR(eig.eigenvalues().minCoeff(), 1e-8, 1e-12);
}

// Motion capture measures poses: its noise enters each truth increment twice but does not
// grow with the interval, while the encoders' per-increment errors add up. Windows of 20
// increments must then see through mocap noise four times the encoder noise.
TEST(CovarianceCalibration, WindowsKeepMotionCaptureNoiseOut) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma_encoder = 0.0005, sigma_mocap = 0.002;  // m per increment / per pose
  std::vector<CalibrationSample> samples;
  double mocap_noise_prev = sigma_mocap * normal(rng);
  for (int k = 0; k < 4000; ++k) {
    const bool rotation = k >= 2000;
    const Vector6d truth = rotation ? vec6(0, 0, 0, 0, 0, 0.05) : vec6(0.015, 0, 0, 0, 0, 0);
    const double mocap_noise = sigma_mocap * normal(rng);
    CalibrationSample s;
    s.t0 = k / 30.0;
    s.t1 = (k + 1) / 30.0;
    s.truth = truth + vec6(mocap_noise - mocap_noise_prev, 0, 0, 0, 0, 0);  // measured by mocap
    s.encoder = truth + vec6(sigma_encoder * normal(rng), 0, 0, 0, 0, 0);
    s.icp = truth + vec6(sigma_encoder * normal(rng), 0, 0, 0, 0, 0);
    mocap_noise_prev = mocap_noise;
    samples.push_back(s);
  }
  CovarianceCalibrationOptions options;
  const double per_increment = calibrateMotionCovariances(samples, options).covariances.encoder_translation(0, 0);
  options.window = 20;
  const double windowed = calibrateMotionCovariances(samples, options).covariances.encoder_translation(0, 0);
  const double truth_variance = sigma_encoder * sigma_encoder;
  std::cout << "encoder x variance: true " << truth_variance << ", per increment " << per_increment << ", windows of 20 "
            << windowed << "\n";
  EXPECT_GT(per_increment, 10.0 * truth_variance);  // dominated by 2 sigma_mocap^2
  EXPECT_NEAR(windowed / truth_variance, 1.0 + 2.0 * 16.0 / 20.0, 0.5);  // sigma_e^2 + 2 sigma_m^2 / 20
  EXPECT_EQ(calibrateMotionCovariances(samples, options).encoder_translation.samples, 100);
  // A window never spans a gap: a sample whose t0 is not its predecessor's t1 starts a new one
  // (50 windows before it, the 10 samples up to it dropped, 49 after).
  samples[1010].t0 += 1.0;
  EXPECT_EQ(calibrateMotionCovariances(samples, options).encoder_translation.samples, 99);
}

TEST(TruthIncrement, InterpolatesAndExpressesInTheEarlierFrame) {
  // 120 Hz motion capture: driving straight at 0.5 m/s heading 30 deg, then turning in place
  // at 1 rad/s.
  std::vector<StampedPose2D> truth;
  const double heading = kPi / 6;
  for (int k = 0; k <= 240; ++k) {
    const double t = k / 120.0;
    truth.push_back({t, Pose2D{1.0 + 0.5 * t * std::cos(heading), 2.0 + 0.5 * t * std::sin(heading), heading}});
  }
  const Pose2D corner = truth.back().pose;
  for (int k = 1; k <= 240; ++k) {
    const double t = 2.0 + k / 120.0;
    truth.push_back({t, Pose2D{corner.x, corner.y, normalizeAngle(heading + (t - 2.0))}});
  }

  // A 30 Hz interval between motion-capture samples: 16.7 mm straight ahead in the base frame.
  const double t0 = 0.1234, t1 = t0 + 1.0 / 30;
  const Vector6d straight = truthIncrement(truth, t0, t1);
  EXPECT_NEAR(straight[kIncX], 0.5 / 30, 1e-12);
  EXPECT_NEAR(straight[kIncY], 0.0, 1e-12);
  EXPECT_NEAR(straight[kIncYaw], 0.0, 1e-12);
  EXPECT_EQ(straight[kIncZ], 0.0);
  EXPECT_EQ(straight[kIncRoll], 0.0);
  EXPECT_EQ(straight[kIncPitch], 0.0);

  const Vector6d turn = truthIncrement(truth, 2.5004, 2.5004 + 1.0 / 30);
  EXPECT_NEAR(turn[kIncYaw], 1.0 / 30, 1e-9);
  EXPECT_NEAR(turn.head<2>().norm(), 0.0, 1e-12);

  // Backwards in time is the inverse motion.
  const Vector6d back = truthIncrement(truth, t1, t0);
  EXPECT_NEAR(back[kIncX], -0.5 / 30, 1e-12);

  // Consecutive increments compose to the whole motion.
  std::vector<double> stamps;
  for (double t = 1.5; t <= 3.5; t += 1.0 / 30) stamps.push_back(t);
  const std::vector<Vector6d> steps = truthIncrements(truth, stamps);
  ASSERT_EQ(steps.size(), stamps.size() - 1);
  Pose2D composed;
  for (const Vector6d& s : steps) composed = composed * pose2DFromIncrement(s);
  const Vector6d whole = truthIncrement(truth, stamps.front(), stamps.back());
  EXPECT_NEAR(composed.x, whole[kIncX], 1e-9);
  EXPECT_NEAR(composed.y, whole[kIncY], 1e-9);
  EXPECT_NEAR(normalizeAngle(composed.yaw - whole[kIncYaw]), 0.0, 1e-9);
  EXPECT_TRUE(steps[3].isApprox(truthIncrement(truth, stamps[3], stamps[4]), 1e-12));
  EXPECT_TRUE(truthIncrements(truth, {1.0}).empty());
}

TEST(TruthIncrement, RejectsBadInput) {
  const std::vector<StampedPose2D> truth{{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {2.0, {2, 0, 0}}};
  EXPECT_THROW(truthIncrement(truth, -0.1, 0.5), std::invalid_argument);
  EXPECT_THROW(truthIncrement(truth, 0.5, 2.1), std::invalid_argument);
  EXPECT_THROW(truthIncrement(truth, kNaN, 0.5), std::invalid_argument);
  EXPECT_THROW(truthIncrement({truth[0]}, 0.0, 0.0), std::invalid_argument);
  std::vector<StampedPose2D> unordered = truth;
  std::swap(unordered[0], unordered[1]);
  EXPECT_THROW(truthIncrement(unordered, 0.5, 0.6), std::invalid_argument);
  std::vector<StampedPose2D> nonfinite = truth;
  nonfinite[1].pose.yaw = kNaN;
  EXPECT_THROW(truthIncrements(nonfinite, {0.1, 0.2}), std::invalid_argument);
  // Stamps on the samples themselves, including both ends.
  EXPECT_NEAR(truthIncrement(truth, 0.0, 2.0)[kIncX], 2.0, 1e-15);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
