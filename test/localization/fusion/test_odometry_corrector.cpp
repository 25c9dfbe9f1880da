// OdometryCorrector::setPose: a pose given from outside (rviz's 2D Pose Estimate) resets
// map -> odom, and the corrections go on from it.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "good_registration.hpp"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"

namespace wheelchair_nav {
namespace {

/// The encoder odometry of a chair driving an arc (0.2 m/s, 0.1 rad/s), covering t in [0, 10] s.
std::optional<Eigen::Isometry3d> arcOdometry(double t) {
  if (t < 0.0 || t > 10.0) return std::nullopt;
  return isometryFromPose2D(Pose2D{2.0 * std::sin(0.1 * t), 2.0 * (1.0 - std::cos(0.1 * t)), 0.1 * t});
}

Vector6d encoderIncrement(double t0, double t1) { return incrementFromIsometry(arcOdometry(t0)->inverse() * *arcOdometry(t1)); }

Matrix6d givenCovariance() {
  Matrix6d c = covarianceFromSigmas(0.5, 0.3, 0.01, 0.01, 0.01, 0.2);
  c(0, 1) = c(1, 0) = 0.05;  // correlated x and y, as a rotated ellipse
  return c;
}

void expectIsometryNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_TRUE(a.matrix().isApprox(b.matrix(), tolerance)) << "\n" << a.matrix() << "\nvs\n" << b.matrix();
}

class SetPose : public ::testing::Test {
 protected:
  OdometryCorrector corrector{IncrementEkfConfig{}};
  const Eigen::Isometry3d given = isometryFromPose2D(Pose2D{1.0, -0.5, 0.3});
};

TEST_F(SetPose, MapToOdomPutsTheChairAtTheGivenPoseAtItsStamp) {
  ASSERT_TRUE(corrector.setPose(4.0, given, givenCovariance(), &arcOdometry));
  expectIsometryNear(corrector.mapToOdom(), given * arcOdometry(4.0)->inverse(), 1e-12);
  expectIsometryNear(corrector.mapToOdom() * *arcOdometry(4.0), given, 1e-12);
  expectIsometryNear(corrector.pose(), given, 1e-12);
  // The covariance comes back in the message's convention, whatever the heading.
  EXPECT_TRUE(corrector.mapCovariance().isApprox(givenCovariance(), 1e-12)) << corrector.mapCovariance();
  EXPECT_TRUE(corrector.initialised());
}

TEST_F(SetPose, TheNextIncrementsAddToTheGivenPose) {
  // Corrections before the pose is given move map -> odom away from identity...
  const Vector6d slip = (Vector6d() << 0.0, 0.0, 0.0, 0.0, 0.0, 0.002).finished();
  ASSERT_TRUE(corrector.correct(1.0, 1.1, test::goodRegistration(encoderIncrement(1.0, 1.1) + slip), &arcOdometry).placed);
  ASSERT_TRUE(corrector.setPose(4.0, given, givenCovariance(), &arcOdometry));
  const Eigen::Isometry3d set_map_to_odom = corrector.mapToOdom();

  // ... an increment that began before the given pose's stamp would move it: ignored.
  const CorrectionStep straddling = corrector.correct(3.95, 4.05, test::goodRegistration(encoderIncrement(3.95, 4.05) + slip), &arcOdometry);
  EXPECT_TRUE(straddling.superseded);
  EXPECT_FALSE(straddling.placed);
  expectIsometryNear(corrector.mapToOdom(), set_map_to_odom, 1e-12);

  // The next one is bridged from the given pose with the encoders, then fused.
  const CorrectionStep next = corrector.correct(4.5, 4.6, test::goodRegistration(encoderIncrement(4.5, 4.6) + slip), &arcOdometry);
  ASSERT_TRUE(next.placed);
  EXPECT_TRUE(next.bridged);
  EXPECT_TRUE(next.fused.icp_used) << next.fused.rejection;
  const Eigen::Isometry3d expected = given * arcOdometry(4.0)->inverse() * *arcOdometry(4.5) *
                                     isometryFromIncrement(next.fused.increment);
  expectIsometryNear(corrector.pose(), expected, 1e-9);
  expectIsometryNear(corrector.mapToOdom(), expected * arcOdometry(4.6)->inverse(), 1e-9);
  // ICP saw a slip the encoders did not: map -> odom moved off the set one, a little.
  const double yaw_change = incrementFromIsometry(set_map_to_odom.inverse() * corrector.mapToOdom())[kIncYaw];
  EXPECT_GT(std::abs(yaw_change), 1e-4);
  EXPECT_LT(std::abs(yaw_change), 0.002 + 1e-9);
}

TEST_F(SetPose, RefusedWithoutOdometryAtTheStampOrWithNonFiniteInput) {
  ASSERT_TRUE(corrector.correct(1.0, 1.1, test::goodRegistration(encoderIncrement(1.0, 1.1)), &arcOdometry).placed);
  const Eigen::Isometry3d before = corrector.mapToOdom();
  EXPECT_FALSE(corrector.setPose(12.0, given, givenCovariance(), &arcOdometry));  // odometry ends at 10 s
  Eigen::Isometry3d broken = given;
  broken.translation().x() = NAN;
  EXPECT_FALSE(corrector.setPose(4.0, broken, givenCovariance(), &arcOdometry));
  Matrix6d bad_covariance = givenCovariance();
  bad_covariance(5, 5) = INFINITY;
  EXPECT_FALSE(corrector.setPose(4.0, given, bad_covariance, &arcOdometry));
  EXPECT_FALSE(corrector.setPose(NAN, given, givenCovariance(), &arcOdometry));
  expectIsometryNear(corrector.mapToOdom(), before, 0.0);
  // Nothing was set: an increment from before 4 s is still used.
  EXPECT_TRUE(corrector.correct(1.1, 1.2, test::goodRegistration(encoderIncrement(1.1, 1.2)), &arcOdometry).placed);
}

TEST_F(SetPose, AResetForgetsTheGivenPose) {
  ASSERT_TRUE(corrector.setPose(4.0, given, givenCovariance(), &arcOdometry));
  corrector.reset();
  expectIsometryNear(corrector.mapToOdom(), Eigen::Isometry3d::Identity(), 0.0);
  const CorrectionStep early = corrector.correct(1.0, 1.1, test::goodRegistration(encoderIncrement(1.0, 1.1)), &arcOdometry);
  EXPECT_TRUE(early.placed);
  EXPECT_FALSE(early.superseded);
}


TEST(ModelledNoise, ThePredictionCarriesTheModelsCovariance) {
  EncoderModelConfig model;
  model.modelled_noise = true;
  model.noise.ticks_per_revolution = 4096;
  OdometryCorrector corrector{IncrementEkfConfig{}, model};
  IcpMeasurement refused = test::goodRegistration(encoderIncrement(1.0, 1.1));
  refused.converged = false;  // the prediction stands: its covariance is W
  const CorrectionStep step = corrector.correct(1.0, 1.1, refused, &arcOdometry);
  ASSERT_TRUE(step.placed);
  ASSERT_FALSE(step.fused.icp_used);
  const Matrix6d W = EncoderNoiseModel(model.noise).covariance(step.predicted_increment, 0.1, EncoderCalibration());
  EXPECT_TRUE(step.fused.covariance.isApprox(W, 1e-12)) << step.fused.covariance << "\nvs\n" << W;
  // Not the calibrated matrix of its motion type.
  const Matrix6d calibrated = 3.0 * MotionCovariances().encoder(step.fused.motion);
  EXPECT_FALSE(step.fused.covariance.isApprox(calibrated, 1e-3));
}

TEST(ModelledNoise, AnAbsurdNoiseConfigIsRefused) {
  EncoderModelConfig model;
  model.modelled_noise = true;
  model.noise.systematic_correlation_s = -1.0;
  EXPECT_THROW(OdometryCorrector(IncrementEkfConfig{}, model), std::invalid_argument);
  model.modelled_noise = false;  // unused: not checked
  EXPECT_NO_THROW(OdometryCorrector(IncrementEkfConfig{}, model));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
