// EncoderNoiseModel: W from how well the chair's geometry is known, not from a fit.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "wheelchair_nav/localization/fusion/encoder_noise_model.hpp"

namespace wheelchair_nav {
namespace {

constexpr double kFrame = 1.0 / 30.0;

Vector6d planarIncrement(double x, double yaw) {
  Vector6d v = Vector6d::Zero();
  v[kIncX] = x;
  v[kIncYaw] = yaw;
  return v;
}

/// Only the systematic terms (no white noise, a negligible floor), so that they can be checked
/// against their closed form.
EncoderNoiseModelConfig systematicOnly() {
  EncoderNoiseModelConfig c;
  c.wheel_noise_per_sqrt_m = 0.0;
  c.ticks_per_revolution = 0;
  c.floor_sigma = 1e-9;
  return c;
}

double yawVariance(const EncoderNoiseModel& model, const Vector6d& increment, double interval,
                   const EncoderCalibration& in_use = EncoderCalibration(), double onset_share = 0.0) {
  return model.covariance(increment, interval, in_use, onset_share)(kIncYaw, kIncYaw);
}

TEST(EncoderNoiseModel, TurnOnTheSpotIsTheWheelbaseUncertaintyCountedOverItsCorrelationTime) {
  const EncoderNoiseModelConfig c = systematicOnly();
  const EncoderNoiseModel model(c);
  const double turn = 0.5 * kFrame;  // 0.5 rad/s
  const double n = c.systematic_correlation_s / kFrame;
  // Wheelbase and distance scale both scale the turn; the radius ratio and onset need travel / an onset.
  const double expected = n * std::pow(turn, 2) * (std::pow(c.wheelbase_scale_sigma, 2) + std::pow(c.distance_scale_sigma, 2));
  EXPECT_NEAR(yawVariance(model, planarIncrement(0.0, turn), kFrame), expected, 1e-6 * expected);
  // No travel: unequal radii (the wheels roll opposite ways) move it forward a little; and
  // sideways only by the turn's half-angle of that.
  const Matrix6d W = model.covariance(planarIncrement(0.0, turn), kFrame, EncoderCalibration());
  const double forward = n * std::pow(0.25 * c.radius_ratio_sigma * turn * c.nominal_wheelbase_m * std::cos(0.5 * turn), 2);
  EXPECT_NEAR(W(kIncX, kIncX), forward, 1e-6 * forward);
  EXPECT_LT(W(kIncY, kIncY), 1e-3 * forward);
}

TEST(EncoderNoiseModel, StraightDriveTurnsOnlyByTheRadiusRatio) {
  const EncoderNoiseModelConfig c = systematicOnly();
  const EncoderNoiseModel model(c);
  const double s = 0.3 * kFrame;  // 0.3 m/s
  const double n = c.systematic_correlation_s / kFrame;
  const double expected_yaw = n * std::pow(c.radius_ratio_sigma * s / c.nominal_wheelbase_m, 2);
  EXPECT_NEAR(yawVariance(model, planarIncrement(s, 0.0), kFrame), expected_yaw, 1e-6 * expected_yaw);
  // The wheelbase is irrelevant on a straight line.
  EncoderNoiseModelConfig wide = c;
  wide.wheelbase_scale_sigma = 0.2;
  EXPECT_NEAR(yawVariance(EncoderNoiseModel(wide), planarIncrement(s, 0.0), kFrame), expected_yaw, 1e-6 * expected_yaw);
  // The distance is the distance scale's.
  const double expected_x = n * std::pow(c.distance_scale_sigma * s, 2);
  EXPECT_NEAR(model.covariance(planarIncrement(s, 0.0), kFrame, EncoderCalibration())(kIncX, kIncX), expected_x,
              1e-6 * expected_x);
}

TEST(EncoderNoiseModel, LearnedSigmasReplaceThePriors) {
  const EncoderNoiseModel model(systematicOnly());
  const Vector6d turn = planarIncrement(0.0, 0.5 * kFrame);
  EncoderCalibration learned;
  learned.wheelbase_scale = 1.04;
  learned.wheelbase_scale_sigma = 0.002;
  learned.distance_scale_sigma = 0.001;
  const double prior = yawVariance(model, turn, kFrame);
  const double after = yawVariance(model, turn, kFrame, learned);
  // (0.002^2 + 0.001^2) / (0.05^2 + 0.02^2): the learning makes the encoders' turn trusted.
  EXPECT_NEAR(after / prior, (0.002 * 0.002 + 0.001 * 0.001) / (0.05 * 0.05 + 0.02 * 0.02), 1e-6);
}

TEST(EncoderNoiseModel, TheCastersOnsetAddsOnlyWhereTheOnsetFalls) {
  const EncoderNoiseModel model(systematicOnly());
  const Vector6d turn = planarIncrement(0.0, 0.5 * kFrame);
  EXPECT_GT(yawVariance(model, turn, kFrame, EncoderCalibration(), 0.2), 10.0 * yawVariance(model, turn, kFrame));
}

TEST(EncoderNoiseModel, TwoFramesInOneIncrementCostWhatTheyCostApart) {
  // Systematic terms: (n / 2) (2 e)^2 = 2 n e^2; white slip: variance in proportion to the
  // travel. So W does not depend on how the motion is cut into increments (dropped frames).
  EncoderNoiseModelConfig c = systematicOnly();
  c.wheel_noise_per_sqrt_m = 0.002;
  const EncoderNoiseModel model(c);
  const double one = yawVariance(model, planarIncrement(0.005, 0.01), kFrame);
  const double two = yawVariance(model, planarIncrement(0.010, 0.02), 2 * kFrame);
  EXPECT_NEAR(two, 2.0 * one, 1e-3 * two);
}

TEST(EncoderNoiseModel, CoarserCountersAddQuantisation) {
  EncoderNoiseModelConfig fine;
  fine.ticks_per_revolution = 4096;
  EncoderNoiseModelConfig coarse = fine;
  coarse.ticks_per_revolution = 1024;
  const Vector6d still = Vector6d::Zero();
  const double tick = 2.0 * M_PI * coarse.wheel_radius_m / 1024;
  // Two wheels' quantisation in the turn: 2 (tick^2 / 6) / b^2, plus the floor.
  const double expected = 2.0 * tick * tick / 6.0 / std::pow(coarse.nominal_wheelbase_m, 2) + std::pow(coarse.floor_sigma, 2);
  EXPECT_NEAR(yawVariance(EncoderNoiseModel(coarse), still, kFrame), expected, 1e-9 * expected + 1e-15);
  EXPECT_GT(yawVariance(EncoderNoiseModel(coarse), still, kFrame), yawVariance(EncoderNoiseModel(fine), still, kFrame));
}

TEST(EncoderNoiseModel, PositiveDefiniteForAnyMotion) {
  const EncoderNoiseModel model;
  for (const Vector6d& v : {Vector6d(Vector6d::Zero()), planarIncrement(0.01, 0.0), planarIncrement(-0.01, 0.02),
                            planarIncrement(0.0, -0.03)}) {
    const Matrix6d W = model.covariance(v, kFrame, EncoderCalibration());
    EXPECT_TRUE(W.isApprox(W.transpose()));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(W).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(EncoderNoiseModel, RefusesBadInputAndAbsurdConfig) {
  const EncoderNoiseModel model;
  Vector6d bad = Vector6d::Zero();
  bad[kIncYaw] = std::nan("");
  EXPECT_THROW(model.covariance(bad, kFrame, EncoderCalibration()), std::invalid_argument);
  EXPECT_THROW(model.covariance(Vector6d::Zero(), 0.0, EncoderCalibration()), std::invalid_argument);
  EncoderNoiseModelConfig c;
  c.wheelbase_scale_sigma = -0.1;
  EXPECT_EQ(c.validate().rfind("wheelbase_scale_sigma:", 0), 0u) << c.validate();
  EXPECT_THROW(EncoderNoiseModel{c}, std::invalid_argument);
  c = EncoderNoiseModelConfig();
  c.systematic_correlation_s = std::nan("");
  EXPECT_EQ(c.validate().rfind("systematic_correlation:", 0), 0u) << c.validate();
  c = EncoderNoiseModelConfig();
  c.floor_sigma = 0.0;
  EXPECT_FALSE(c.validate().empty());
  EXPECT_TRUE(EncoderNoiseModelConfig().validate().empty());
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
