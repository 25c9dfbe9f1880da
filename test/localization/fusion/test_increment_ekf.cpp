#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "good_registration.hpp"
#include "six_dof_vectors.hpp"
#include "throw_expectations.hpp"
#include "validation_expectations.hpp"
#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"
#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/localization/fusion/pose_accumulator.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::diag6;
using test::vec6;

/// The same W and V for both motion types.
IncrementEkfConfig configWith(const Matrix6d& W, const Matrix6d& V) {
  IncrementEkfConfig c;
  c.covariances.encoder_translation = c.covariances.encoder_rotation = W;
  c.covariances.icp_translation = c.covariances.icp_rotation = V;
  return c;
}

/// A random symmetric positive definite matrix with eigenvalues in [lo, hi].
Matrix6d randomCovariance(std::mt19937& rng, double lo, double hi) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(lo, hi);
  Matrix6d a;
  for (int i = 0; i < 36; ++i) a(i / 6, i % 6) = n(rng);
  const Eigen::HouseholderQR<Matrix6d> qr(a);
  const Matrix6d Q = qr.householderQ();
  Vector6d ev;
  for (int i = 0; i < 6; ++i) ev[i] = u(rng);
  Matrix6d c = Q * ev.asDiagonal() * Q.transpose();
  return 0.5 * (c + c.transpose());
}

bool isPositiveSemiDefinite(const Matrix6d& m, double tol) {
  return Eigen::SelfAdjointEigenSolver<Matrix6d>(0.5 * (m + m.transpose())).eigenvalues().minCoeff() >= -tol;
}

std::string tempPath(const std::string& name) { return "/tmp/wheelchair_nav_test_increment_ekf_" + name; }

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// Asserts that loading `text` fails with a message naming the file and `expected`.
void expectLoadError(const std::string& text, const std::string& expected) {
  const std::string path = tempPath("bad.yaml");
  writeFile(path, text);
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { loadMotionCovariancesYaml(path); }, {path, expected}))
      << "loading:\n" << text;
  std::remove(path.c_str());
}

std::string list36(const Matrix6d& m) {
  std::string s = "[";
  for (int k = 0; k < 36; ++k) s += (k ? ", " : "") + std::to_string(m(k / 6, k % 6));
  return s + "]";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// increment.hpp

TEST(Increment, IsometryRoundTripUsesTfRollPitchYaw) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int k = 0; k < 200; ++k) {
    const Vector6d inc = vec6(u(rng), u(rng), u(rng), 2 * u(rng), u(rng), 2 * u(rng));
    const Eigen::Isometry3d T = isometryFromIncrement(inc);
    // tf convention: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(inc[5], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(inc[4], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(inc[3], Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    ASSERT_TRUE(T.linear().isApprox(expected, 1e-12));
    ASSERT_TRUE(incrementFromIsometry(T).isApprox(inc, 1e-9)) << incrementFromIsometry(T).transpose();
  }
  // Gimbal lock: only the rotation has to survive.
  const Vector6d locked = vec6(0, 0, 0, 0.3, kPi / 2, 0.1);
  const Eigen::Isometry3d T = isometryFromIncrement(locked);
  EXPECT_TRUE(isometryFromIncrement(incrementFromIsometry(T)).linear().isApprox(T.linear(), 1e-9));
}

TEST(Increment, PlanarConversionsAgreeWithPose2D) {
  const Pose2D a{1.0, -2.0, 2.5}, b{0.3, 0.4, 1.2};
  const Vector6d inc = incrementFromPose2D(a);
  EXPECT_EQ(inc[kIncZ], 0.0);
  EXPECT_EQ(inc[kIncRoll], 0.0);
  EXPECT_EQ(inc[kIncPitch], 0.0);
  const Pose2D back = pose2DFromIncrement(inc);
  EXPECT_DOUBLE_EQ(back.x, a.x);
  EXPECT_DOUBLE_EQ(back.yaw, a.yaw);
  // Composition in 3-D and in the plane agree.
  const Pose2D ab = a * b;
  const Pose2D ab3 = planarProjection(isometryFromPose2D(a) * isometryFromPose2D(b));
  EXPECT_NEAR(ab3.x, ab.x, 1e-12);
  EXPECT_NEAR(ab3.y, ab.y, 1e-12);
  EXPECT_NEAR(normalizeAngle(ab3.yaw - ab.yaw), 0.0, 1e-12);
}

TEST(Increment, DifferenceWrapsAngles) {
  const Vector6d d = incrementDifference(vec6(1, 0, 0, 0, 0, kPi - 0.01), vec6(0.5, 0, 0, 0, 0, -kPi + 0.01));
  EXPECT_DOUBLE_EQ(d[kIncX], 0.5);
  EXPECT_NEAR(d[kIncYaw], -0.02, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Fusion arithmetic

TEST(IncrementEkf, ScalarFusionIsTheCovarianceWeightedMean) {
  const double w = 4e-6, v = 1e-6;
  IncrementEkf ekf(configWith(diag6(w, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6), diag6(v, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6)));
  const Vector6d encoder = vec6(0.010, 0, 0, 0, 0, 0);
  const Vector6d icp = vec6(0.015, 0, 0, 0, 0, 0);
  const FusionResult r = ekf.fuse(encoder, test::goodRegistration(icp));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_EQ(r.rejection, "");
  EXPECT_EQ(r.motion, MotionType::kTranslation);
  EXPECT_EQ(r.constrained_directions, 6);
  // x_fused = (v x_enc + w x_icp) / (w + v), var = w v / (w + v).
  EXPECT_NEAR(r.increment[kIncX], (v * 0.010 + w * 0.015) / (w + v), 1e-12);
  EXPECT_NEAR(r.increment[kIncX], 0.014, 1e-12);
  EXPECT_NEAR(r.covariance(0, 0), w * v / (w + v), 1e-15);
  EXPECT_GT(r.increment[kIncX], encoder[kIncX]);
  EXPECT_LT(r.increment[kIncX], icp[kIncX]);
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(r.increment[i], 0.0, 1e-15);
  // d^2 = innovation^2 / (w + v).
  EXPECT_NEAR(r.mahalanobis2, 0.005 * 0.005 / (w + v), 1e-9);
  EXPECT_TRUE(ekf.state().isApprox(r.increment));
}

TEST(IncrementEkf, EqualCovariancesGiveTheMidpoint) {
  const Matrix6d C = diag6(1e-6, 2e-6, 1e-6, 1e-5, 1e-5, 3e-5);
  IncrementEkf ekf(configWith(C, C));
  const Vector6d encoder = vec6(0.016, 0.001, 0.0, 0.0, 0.0, 0.002);
  const Vector6d icp = vec6(0.018, -0.001, 0.001, 0.003, -0.002, -0.004);
  const FusionResult r = ekf.fuse(encoder, test::goodRegistration(icp));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_TRUE(r.increment.isApprox(0.5 * (encoder + icp), 1e-12)) << r.increment.transpose();
  EXPECT_TRUE(r.covariance.isApprox(0.5 * C, 1e-12));
}

TEST(IncrementEkf, MidpointAcrossThePiSeam) {
  const Matrix6d C = diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-4);
  IncrementEkf ekf(configWith(C, C));
  const FusionResult r = ekf.fuse(vec6(0, 0, 0, 0, 0, kPi - 0.005), test::goodRegistration(vec6(0, 0, 0, 0, 0, -kPi + 0.005)));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_NEAR(std::abs(r.increment[kIncYaw]), kPi, 1e-12);
}

TEST(IncrementEkf, HugeMeasurementNoiseKeepsThePrediction) {
  IncrementEkf ekf(configWith(diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5), Matrix6d::Identity() * 1e6));
  const Vector6d encoder = vec6(0.016, 0.001, 0.0, 0.0, 0.0, 0.002);
  const FusionResult r = ekf.fuse(encoder, test::goodRegistration(vec6(0.03, 0.01, 0.01, 0.01, 0.01, 0.02)));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_TRUE((r.increment - encoder).cwiseAbs().maxCoeff() < 1e-12) << r.increment.transpose();
}

TEST(IncrementEkf, TinyMeasurementNoiseReturnsTheMeasurement) {
  IncrementEkf ekf(configWith(diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5), Matrix6d::Identity() * 1e-16));
  const Vector6d icp = vec6(0.017, 0.0005, 0.0005, 0.001, -0.001, 0.004);
  const FusionResult r = ekf.fuse(vec6(0.016, 0.0, 0.0, 0.0, 0.0, 0.002), test::goodRegistration(icp));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_TRUE((r.increment - icp).cwiseAbs().maxCoeff() < 1e-9) << r.increment.transpose();
  EXPECT_LT(r.covariance.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(IncrementEkf, FullCovarianceUpdateMatchesTheInformationForm) {
  std::mt19937 rng(3);
  const Matrix6d W = randomCovariance(rng, 1e-6, 1e-5);
  const Matrix6d V = randomCovariance(rng, 1e-6, 1e-5);
  IncrementEkf ekf(configWith(W, V));
  const Vector6d e = vec6(0.016, 0.0, 0.0, 0.0, 0.0, 0.002);
  const Vector6d m = vec6(0.018, 0.001, -0.001, 0.001, 0.0, 0.0);
  const FusionResult r = ekf.fuse(e, test::goodRegistration(m));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  // With H = I: P = (W^-1 + V^-1)^-1 and S = P (W^-1 e + V^-1 m).
  const Matrix6d P = (W.inverse() + V.inverse()).inverse();
  EXPECT_TRUE(r.covariance.isApprox(P, 1e-9));
  EXPECT_TRUE(r.increment.isApprox(P * (W.inverse() * e + V.inverse() * m), 1e-9));
}

// ---------------------------------------------------------------------------------------------
// Prediction and motion type

TEST(IncrementEkf, MotionTypeRuleThresholds) {
  MotionTypeRule rule;
  rule.rotation_threshold_rad_per_m = 2.0;
  rule.min_rotation_rad = 0.001;
  EXPECT_EQ(rule.classify(Vector6d::Zero()), MotionType::kTranslation);
  EXPECT_EQ(rule.classify(vec6(0.0, 0, 0, 0, 0, 0.0011)), MotionType::kRotation);      // turning in place
  EXPECT_EQ(rule.classify(vec6(0.0, 0, 0, 0, 0, -0.0009)), MotionType::kTranslation);  // quantisation
  // 0.02 m travelled: the boundary is 2 * 0.02 + 0.001 = 0.041 rad.
  EXPECT_EQ(rule.classify(vec6(0.02, 0, 0, 0, 0, 0.040)), MotionType::kTranslation);
  EXPECT_EQ(rule.classify(vec6(0.02, 0, 0, 0, 0, -0.042)), MotionType::kRotation);
  EXPECT_STREQ(motionTypeName(MotionType::kRotation), "rotation");
  EXPECT_STREQ(motionTypeName(MotionType::kTranslation), "translation");
}

TEST(IncrementEkf, MotionTypeSelectsWAndV) {
  IncrementEkfConfig c;
  MotionCovariances& m = c.covariances;
  m.encoder_translation = diag6(1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6);
  m.encoder_rotation = diag6(2e-6, 2e-6, 2e-6, 2e-6, 2e-6, 1e-4);
  m.icp_translation = diag6(9e-6, 9e-6, 9e-6, 9e-6, 9e-6, 9e-6);
  m.icp_rotation = diag6(3e-6, 3e-6, 3e-6, 3e-6, 3e-6, 4e-6);
  IncrementEkf ekf(c);

  // Straight: 17 mm forward.
  const Vector6d straight = arcIncrement(0.017, 0.017, 0.56).x * Vector6d::Unit(kIncX);
  FusionResult p = ekf.predict(straight);
  EXPECT_EQ(p.motion, MotionType::kTranslation);
  EXPECT_FALSE(p.icp_used);
  EXPECT_TRUE(p.covariance.isApprox(m.encoder_translation));
  FusionResult r = ekf.update(test::goodRegistration(straight));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_TRUE(r.covariance.isApprox((m.encoder_translation.inverse() + m.icp_translation.inverse()).inverse(), 1e-12));

  // Turning in place at 1 rad/s: 33 mrad per frame from opposite wheel travels, eq. 7.
  const Vector6d turn = incrementFromPose2D(arcIncrement(-0.00933, 0.00933, 0.56));
  p = ekf.predict(turn);
  EXPECT_EQ(p.motion, MotionType::kRotation);
  EXPECT_TRUE(p.covariance.isApprox(m.encoder_rotation));
  r = ekf.update(test::goodRegistration(turn));
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_EQ(r.motion, MotionType::kRotation);
  EXPECT_TRUE(r.covariance.isApprox((m.encoder_rotation.inverse() + m.icp_rotation.inverse()).inverse(), 1e-12));
}

TEST(IncrementEkf, PreviousStateDoesNotEnterThePrediction) {
  const Matrix6d W = diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5);
  IncrementEkf ekf(configWith(W, W));
  ekf.fuse(vec6(0.02, 0, 0, 0, 0, 0), test::goodRegistration(vec6(0.021, 0, 0, 0, 0, 0)));
  const FusionResult p = ekf.predict(vec6(0.01, 0, 0, 0, 0, 0));
  // F = 0 (eq. 7 has no previous-state term): P^ = W, S^ = the encoder increment.
  EXPECT_TRUE(p.covariance.isApprox(W));
  EXPECT_TRUE(p.increment.isApprox(vec6(0.01, 0, 0, 0, 0, 0)));
  EXPECT_EQ(p.rejection, "prediction only");
  EXPECT_TRUE(ekf.hasPrediction());
  ekf.update(test::goodRegistration(vec6(0.01, 0, 0, 0, 0, 0)));
  EXPECT_FALSE(ekf.hasPrediction());
  EXPECT_THROW(ekf.update(test::goodRegistration(Vector6d::Zero())), std::logic_error);
  EXPECT_THROW(ekf.predict(vec6(kNaN, 0, 0, 0, 0, 0)), std::invalid_argument);
  ekf.reset();
  EXPECT_TRUE(ekf.state().isZero());
  EXPECT_FALSE(ekf.hasPrediction());
}

// ---------------------------------------------------------------------------------------------
// Gating

TEST(IncrementEkf, GatesRejectBadRegistrations) {
  IncrementEkf ekf;  // defaults: inliers >= 0.3, fitness <= 2.5e-3, gate 0.999
  const Vector6d encoder = vec6(0.016, 0, 0, 0, 0, 0);
  const Vector6d close = vec6(0.017, 0.001, 0, 0, 0, 0.001);

  const FusionResult good = ekf.fuse(encoder, test::goodRegistration(close));
  EXPECT_TRUE(good.icp_used) << good.rejection;
  EXPECT_LT(good.mahalanobis2, chiSquareQuantile(0.999, 6));

  auto expectRejected = [&](const IcpMeasurement& icp, const std::string& reason) {
    const FusionResult r = ekf.fuse(encoder, icp);
    EXPECT_FALSE(r.icp_used) << reason;
    EXPECT_NE(r.rejection.find(reason), std::string::npos) << r.rejection;
    // The paper's worst case: the encoder increment stands with its own covariance.
    EXPECT_TRUE(r.increment.isApprox(encoder));
    EXPECT_TRUE(r.covariance.isApprox(ekf.config().covariances.encoder_translation));
    EXPECT_TRUE(ekf.state().isApprox(encoder));
    return r;
  };

  IcpMeasurement icp = test::goodRegistration(close);
  icp.converged = false;
  expectRejected(icp, "not converged");

  icp = test::goodRegistration(close);
  icp.inlier_ratio = 0.1;
  expectRejected(icp, "inlier ratio");

  icp = test::goodRegistration(close);
  icp.fitness = 0.01;
  expectRejected(icp, "fitness");

  icp = test::goodRegistration(close);
  icp.increment[kIncPitch] = kNaN;
  expectRejected(icp, "non-finite");

  icp = test::goodRegistration(close);
  icp.fitness = kNaN;
  expectRejected(icp, "non-finite");

  icp = test::goodRegistration(close);
  icp.has_information = true;
  icp.information = Matrix6d::Identity();
  icp.information(2, 2) = std::numeric_limits<double>::infinity();
  expectRejected(icp, "non-finite");

  // A registration that slipped by 20 cm in one frame.
  const FusionResult outlier = expectRejected(test::goodRegistration(vec6(0.216, 0, 0, 0, 0, 0)), "Mahalanobis");
  EXPECT_GT(outlier.mahalanobis2, chiSquareQuantile(0.999, 6));
  EXPECT_EQ(outlier.constrained_directions, 6);

  IncrementEkfConfig ungated;
  ungated.mahalanobis_gate = false;
  IncrementEkf accepting(ungated);
  EXPECT_TRUE(accepting.fuse(encoder, test::goodRegistration(vec6(0.216, 0, 0, 0, 0, 0))).icp_used);
}

TEST(IncrementEkf, MahalanobisGateFollowsTheChiSquareQuantile) {
  const double w = 1e-6, v = 1e-6;
  IncrementEkfConfig c = configWith(Matrix6d::Identity() * w, Matrix6d::Identity() * v);
  c.gate_probability = 0.99;
  IncrementEkf ekf(c);
  const double gate = chiSquareQuantile(0.99, 6);
  // d^2 = dx^2 / (w + v): just inside and just outside the gate.
  const double edge = std::sqrt(gate * (w + v));
  EXPECT_TRUE(ekf.fuse(Vector6d::Zero(), test::goodRegistration(0.99 * edge * Vector6d::Unit(kIncX))).icp_used);
  EXPECT_FALSE(ekf.fuse(Vector6d::Zero(), test::goodRegistration(1.01 * edge * Vector6d::Unit(kIncX))).icp_used);
}

// A stuck left counter while the chair drives straight: the encoders report a turn that ICP,
// frame after frame, does not see. The first encoder_suspect_after - 1 registrations are
// rejected as outliers; from then on the encoders are the suspect and ICP corrects them.
TEST(IncrementEkf, PersistentDisagreementMakesTheEncodersSuspect) {
  IncrementEkfConfig c = configWith(diag6(1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6), diag6(1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8));
  c.encoder_suspect_after = 4;
  IncrementEkf ekf(c);
  const Vector6d encoder = vec6(0.016, 0, 0, 0, 0, 0.02);  // 0.6 rad/s of turning that is not there
  const Vector6d truth = vec6(0.016, 0, 0, 0, 0, 0);
  for (int k = 1; k < 4; ++k) {
    const FusionResult r = ekf.fuse(encoder, test::goodRegistration(truth));
    EXPECT_FALSE(r.icp_used) << k;
    EXPECT_FALSE(r.encoders_suspect) << k;
    EXPECT_EQ(r.disagreements, k);
    EXPECT_TRUE(r.increment.isApprox(encoder));
  }
  for (int k = 4; k < 10; ++k) {
    const FusionResult r = ekf.fuse(encoder, test::goodRegistration(truth));
    ASSERT_TRUE(r.icp_used) << k << ": " << r.rejection;
    EXPECT_TRUE(r.encoders_suspect);
    EXPECT_EQ(r.disagreements, k);
    // The fading factor d^2 / m makes the inflated prediction consistent with the innovation.
    EXPECT_NEAR(r.prediction_inflation, r.mahalanobis2 / 6.0, 1e-9 * r.mahalanobis2);
    EXPECT_GT(r.prediction_inflation, 1.0);
    EXPECT_LT(std::abs(r.increment[kIncYaw]), 0.01 * 0.02) << "ICP's yaw, not the stuck counter's";
    EXPECT_NEAR(r.increment[kIncX], 0.016, 1e-6);
    EXPECT_TRUE(isPositiveSemiDefinite(r.covariance, 1e-18));
  }
  // The counter works again: the first innovation inside the gate ends the suspicion.
  const FusionResult agreed = ekf.fuse(truth, test::goodRegistration(truth));
  EXPECT_TRUE(agreed.icp_used);
  EXPECT_FALSE(agreed.encoders_suspect);
  EXPECT_EQ(agreed.prediction_inflation, 1.0);
  EXPECT_FALSE(ekf.fuse(encoder, test::goodRegistration(truth)).icp_used) << "counting starts again";
}

// Outliers of ICP itself come one or two at a time; registrations the quality gates reject
// neither count as disagreement nor end it.
TEST(IncrementEkf, IsolatedOutliersNeverMakeTheEncodersSuspect) {
  IncrementEkfConfig c = configWith(Matrix6d::Identity() * 1e-6, Matrix6d::Identity() * 1e-6);
  c.encoder_suspect_after = 3;
  IncrementEkf ekf(c);
  const Vector6d encoder = vec6(0.016, 0, 0, 0, 0, 0);
  const IcpMeasurement outlier = test::goodRegistration(vec6(0.216, 0, 0, 0, 0, 0));
  IcpMeasurement unconverged = test::goodRegistration(encoder);
  unconverged.converged = false;
  for (int round = 0; round < 5; ++round) {
    EXPECT_FALSE(ekf.fuse(encoder, outlier).icp_used);
    EXPECT_FALSE(ekf.fuse(encoder, unconverged).icp_used);
    EXPECT_FALSE(ekf.fuse(encoder, outlier).icp_used);
    EXPECT_TRUE(ekf.fuse(encoder, test::goodRegistration(encoder)).icp_used);
  }
  EXPECT_FALSE(ekf.fuse(encoder, outlier).icp_used);
  EXPECT_FALSE(ekf.fuse(encoder, outlier).icp_used);
  EXPECT_TRUE(ekf.fuse(encoder, outlier).encoders_suspect) << "the third in a row";
  ekf.reset();
  EXPECT_FALSE(ekf.fuse(encoder, outlier).encoders_suspect) << "reset() forgets the disagreement";

  c.encoder_suspect_after = 0;  // the paper's filter: every outlier rejected
  IncrementEkf paper(c);
  for (int k = 0; k < 20; ++k) EXPECT_FALSE(paper.fuse(encoder, outlier).icp_used);
  c.encoder_suspect_after = -1;
  EXPECT_NE(c.validate().find("encoder_suspect_after"), std::string::npos);
}

// Frames dropped: an increment over 10 intervals carries 10 W, so a measurement the gate
// rejects against one interval's W passes against ten, and the prediction's covariance says so.
TEST(IncrementEkf, LongerIntervalsScaleTheEncoderCovariance) {
  const double w = 1e-6, v = 1e-6;
  IncrementEkfConfig c = configWith(Matrix6d::Identity() * w, Matrix6d::Identity() * v);
  IncrementEkf ekf(c);
  EXPECT_NEAR(ekf.predict(Vector6d::Zero(), 10.0).covariance(0, 0), 10.0 * w, 1e-15);
  const double edge = std::sqrt(chiSquareQuantile(c.gate_probability, 6) * (w + v));
  const IcpMeasurement far = test::goodRegistration(1.5 * edge * Vector6d::Unit(kIncX));
  EXPECT_FALSE(ekf.fuse(Vector6d::Zero(), far).icp_used);
  const FusionResult long_gap = ekf.fuse(Vector6d::Zero(), far, 10.0);
  EXPECT_TRUE(long_gap.icp_used) << long_gap.rejection;
  EXPECT_NEAR(long_gap.increment[kIncX], far.increment[kIncX] * 10.0 * w / (10.0 * w + v), 1e-12);
  EXPECT_THROW(ekf.predict(Vector6d::Zero(), 0.5), std::invalid_argument);
}

TEST(ChiSquare, QuantilesMatchTables) {
  EXPECT_NEAR(chiSquareQuantile(0.95, 1), 3.8415, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.95, 4), 9.4877, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.99, 5), 15.0863, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.999, 1), 10.8276, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.999, 2), 13.8155, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.999, 3), 16.2662, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.999, 6), 22.4577, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.5, 2), 2.0 * std::log(2.0), 1e-9);
  EXPECT_THROW(chiSquareQuantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(0.9, 7), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(0.9, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Degenerate geometry

TEST(IncrementEkf, DegenerateXYKeepsTheEncoderAndFusesYaw) {
  // A scene that fixes the rotation but not x and y (e.g. a flat floor and a distant wall).
  const double w_yaw = 1e-4, v_yaw = 9e-6;
  IncrementEkf ekf(configWith(diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, w_yaw), diag6(1e-6, 1e-6, 1e-6, 1e-5, 1e-5, v_yaw)));
  const Vector6d encoder = vec6(0.016, 0.0, 0.0, 0.0, 0.0, 0.02);
  IcpMeasurement icp = test::goodRegistration(vec6(0.060, 0.030, 0.0, 0.0, 0.0, 0.03));
  icp.has_information = true;
  icp.information = diag6(1e-3, 2e-3, 800.0, 1500.0, 1200.0, 1000.0);
  const FusionResult r = ekf.fuse(encoder, icp);
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_EQ(r.constrained_directions, 4);
  EXPECT_NEAR(r.increment[kIncX], encoder[kIncX], 1e-15);
  EXPECT_NEAR(r.increment[kIncY], encoder[kIncY], 1e-15);
  EXPECT_NEAR(r.increment[kIncYaw], (v_yaw * 0.02 + w_yaw * 0.03) / (w_yaw + v_yaw), 1e-12);
  // x, y keep the prediction's variance; yaw is reduced.
  EXPECT_NEAR(r.covariance(0, 0), 1e-6, 1e-18);
  EXPECT_NEAR(r.covariance(1, 1), 1e-6, 1e-18);
  EXPECT_NEAR(r.covariance(5, 5), w_yaw * v_yaw / (w_yaw + v_yaw), 1e-15);

  // Without the information matrix the 4.4 cm x error is fused (and here gated as an outlier).
  icp.has_information = false;
  const FusionResult full = ekf.fuse(encoder, icp);
  EXPECT_EQ(full.constrained_directions, 6);
  EXPECT_FALSE(full.icp_used);
}

TEST(IncrementEkf, DegenerateDirectionNeedNotBeAnAxis) {
  const Matrix6d C = Matrix6d::Identity() * 1e-6;
  IncrementEkf ekf(configWith(C, C));
  // Unconstrained along (1, 1, 0, ...)/sqrt 2: a corridor at 45 degrees.
  Vector6d along = Vector6d::Zero();
  along[0] = along[1] = std::sqrt(0.5);
  Vector6d across = Vector6d::Zero();
  across[0] = std::sqrt(0.5);
  across[1] = -std::sqrt(0.5);
  IcpMeasurement icp = test::goodRegistration(vec6(0.003, -0.001, 0, 0, 0, 0));
  icp.has_information = true;
  icp.information = Matrix6d::Identity() * 100.0 - 100.0 * along * along.transpose() + 1e-4 * along * along.transpose();
  const Vector6d encoder = Vector6d::Zero();
  const FusionResult r = ekf.fuse(encoder, icp);
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_EQ(r.constrained_directions, 5);
  const Vector6d change = r.increment - encoder;
  EXPECT_NEAR(change.dot(along), 0.0, 1e-15);
  EXPECT_NEAR(change.dot(across), 0.5 * (icp.increment - encoder).dot(across), 1e-15);
}

TEST(IncrementEkf, NoConstrainedDirectionRejects) {
  IncrementEkf ekf;
  IcpMeasurement icp = test::goodRegistration(vec6(0.016, 0, 0, 0, 0, 0));
  icp.has_information = true;
  icp.information = Matrix6d::Zero();
  const FusionResult r = ekf.fuse(vec6(0.016, 0, 0, 0, 0, 0), icp);
  EXPECT_FALSE(r.icp_used);
  EXPECT_NE(r.rejection.find("degenerate"), std::string::npos) << r.rejection;
}

// ---------------------------------------------------------------------------------------------
// Measurement covariance source

TEST(IncrementEkf, RegistrationCovarianceReplacesTheCalibratedOne) {
  const double w = 4e-6;
  IncrementEkfConfig c = configWith(Matrix6d::Identity() * w, Matrix6d::Identity() * 1e-6);
  c.measurement_covariance = MeasurementCovarianceSource::kRegistration;
  c.registration_covariance_scale = 2.0;
  IncrementEkf ekf(c);
  IcpMeasurement icp = test::goodRegistration(vec6(0.002, 0, 0, 0, 0, 0));
  FusionResult r = ekf.fuse(Vector6d::Zero(), icp);
  EXPECT_FALSE(r.icp_used);
  EXPECT_EQ(r.rejection, "no registration covariance");

  icp.has_covariance = true;
  icp.covariance = Matrix6d::Identity() * 2e-6;  // scaled: V = 4e-6 = W
  r = ekf.fuse(Vector6d::Zero(), icp);
  ASSERT_TRUE(r.icp_used) << r.rejection;
  EXPECT_NEAR(r.increment[kIncX], 0.001, 1e-12);
  EXPECT_NEAR(r.covariance(0, 0), 0.5 * w, 1e-15);
}

TEST(IncrementEkf, MaxCovarianceBoundsCalibratedAndRegistration) {
  const double w = 1e-6;
  IncrementEkfConfig c = configWith(Matrix6d::Identity() * w, diag6(1e-6, 4e-6, 1e-6, 1e-6, 1e-6, 1e-6));
  c.measurement_covariance = MeasurementCovarianceSource::kMax;
  IncrementEkf ekf(c);
  IcpMeasurement icp = test::goodRegistration(Vector6d::Zero());
  icp.has_covariance = true;
  icp.covariance = diag6(4e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6);
  FusionResult r = ekf.fuse(Vector6d::Zero(), icp);
  ASSERT_TRUE(r.icp_used) << r.rejection;
  // Diagonal matrices: the element-wise maximum, V = diag(4, 4, 1, ...) e-6.
  EXPECT_NEAR(r.covariance(0, 0), w * 4e-6 / (w + 4e-6), 1e-15);
  EXPECT_NEAR(r.covariance(1, 1), w * 4e-6 / (w + 4e-6), 1e-15);
  EXPECT_NEAR(r.covariance(2, 2), 0.5 * w, 1e-15);

  // Full matrices: recover V from P = (W^-1 + V^-1)^-1 and check V >= both.
  std::mt19937 rng(11);
  for (int k = 0; k < 5; ++k) {
    const Matrix6d W = randomCovariance(rng, 1e-6, 1e-5);
    const Matrix6d Vcal = randomCovariance(rng, 1e-6, 1e-5);
    const Matrix6d Vreg = randomCovariance(rng, 1e-6, 1e-5);
    IncrementEkfConfig fc = configWith(W, Vcal);
    fc.measurement_covariance = MeasurementCovarianceSource::kMax;
    fc.mahalanobis_gate = false;
    IncrementEkf f(fc);
    icp.covariance = Vreg;
    r = f.fuse(Vector6d::Zero(), icp);
    ASSERT_TRUE(r.icp_used) << r.rejection;
    const Matrix6d V = (r.covariance.inverse() - W.inverse()).inverse();
    EXPECT_TRUE(isPositiveSemiDefinite(V - Vcal, 1e-10)) << k;
    EXPECT_TRUE(isPositiveSemiDefinite(V - Vreg, 1e-10)) << k;
  }
}

// ---------------------------------------------------------------------------------------------
// Monte Carlo: fusing unbiased inputs beats both

TEST(IncrementEkf, MonteCarloFusedErrorIsBelowBothInputs) {
  IncrementEkf ekf;  // the uncalibrated defaults, which are the truth here
  const MotionCovariances& m = ekf.config().covariances;
  std::mt19937 rng(2024);
  std::normal_distribution<double> n(0.0, 1.0);
  for (MotionType motion : {MotionType::kTranslation, MotionType::kRotation}) {
    const Matrix6d W = m.encoder(motion), V = m.icp(motion);
    const Matrix6d Lw = W.llt().matrixL(), Lv = V.llt().matrixL();
    const Vector6d truth =
        // The turn is 2 rad/s so that encoder noise (10 mrad in yaw) never makes it a translation.
        motion == MotionType::kRotation ? vec6(0.0, 0.0, 0.0, 0.0, 0.0, 0.066) : vec6(0.017, 0.0, 0.0, 0.0, 0.0, 0.0);
    const int N = 4000;
    Vector6d sq_enc = Vector6d::Zero(), sq_icp = Vector6d::Zero(), sq_fused = Vector6d::Zero();
    int used = 0;
    for (int k = 0; k < N; ++k) {
      Vector6d a, b;
      for (int i = 0; i < 6; ++i) a[i] = n(rng), b[i] = n(rng);
      const Vector6d enc = truth + Lw * a, icp = truth + Lv * b;
      const FusionResult r = ekf.fuse(enc, test::goodRegistration(icp));
      ASSERT_EQ(r.motion, motion);
      used += r.icp_used;
      sq_enc += (enc - truth).cwiseAbs2();
      sq_icp += (icp - truth).cwiseAbs2();
      sq_fused += (r.increment - truth).cwiseAbs2();
    }
    EXPECT_GT(used, N * 0.99);  // 0.1 % false alarms of the gate expected
    const Vector6d expected = (W.inverse() + V.inverse()).inverse().diagonal();
    for (int i = 0; i < 6; ++i) {
      const double var_fused = sq_fused[i] / N;
      EXPECT_LT(var_fused, sq_enc[i] / N) << motionTypeName(motion) << " component " << i;
      EXPECT_LT(var_fused, sq_icp[i] / N) << motionTypeName(motion) << " component " << i;
      EXPECT_NEAR(var_fused / expected[i], 1.0, 0.1) << motionTypeName(motion) << " component " << i;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Configuration and YAML

TEST(IncrementEkfConfig, ValidateNamesTheBadParameter) {
  EXPECT_EQ(IncrementEkfConfig().validate(), "");
  EXPECT_EQ(MotionCovariances().validate(), "");
  // The defaults trust the encoders less in yaw while turning, as the paper found.
  const MotionCovariances d;
  EXPECT_GT(d.encoder_rotation(5, 5), 10 * d.encoder_translation(5, 5));

  test::expectProblemsName(IncrementEkfConfig{}, test::KeyAt::kStart, {
      {"min_inlier_ratio:", [](auto& c) { c.min_inlier_ratio = 1.5; }},
      {"max_fitness:", [](auto& c) { c.max_fitness = 0; }},
      {"gate_probability:", [](auto& c) { c.gate_probability = 1.0; }},
      {"degeneracy_threshold:", [](auto& c) { c.degeneracy_threshold = -1; }},
      {"registration_covariance_scale:", [](auto& c) { c.registration_covariance_scale = kNaN; }},
      {"motion_rule.min_rotation_rad:", [](auto& c) { c.motion_rule.min_rotation_rad = -1; }},
  });
  const auto problem = [](void (*edit)(IncrementEkfConfig&)) { return test::edited(IncrementEkfConfig{}, edit).validate(); };
  EXPECT_EQ(problem([](IncrementEkfConfig& c) { c.covariances.icp_rotation(0, 0) = -1; }),
            "covariances.icp_rotation: not positive definite");
  EXPECT_EQ(problem([](IncrementEkfConfig& c) { c.covariances.encoder_rotation(0, 1) = 1e-7; }),
            "covariances.encoder_rotation: not symmetric");
  EXPECT_EQ(problem([](IncrementEkfConfig& c) { c.max_fitness = std::numeric_limits<double>::infinity(); }), "");

  IncrementEkfConfig bad;
  bad.min_inlier_ratio = -0.1;
  EXPECT_THROW(IncrementEkf{bad}, std::invalid_argument);

  MeasurementCovarianceSource s = MeasurementCovarianceSource::kCalibrated;
  EXPECT_TRUE(parseMeasurementCovarianceSource("max", &s));
  EXPECT_EQ(s, MeasurementCovarianceSource::kMax);
  EXPECT_TRUE(parseMeasurementCovarianceSource("registration", &s));
  EXPECT_EQ(s, MeasurementCovarianceSource::kRegistration);
  EXPECT_FALSE(parseMeasurementCovarianceSource("hessian", &s));
  EXPECT_EQ(s, MeasurementCovarianceSource::kRegistration);
  EXPECT_STREQ(measurementCovarianceSourceName(MeasurementCovarianceSource::kCalibrated), "calibrated");
}

TEST(MotionCovariancesYaml, RoundTripIsExact) {
  std::mt19937 rng(5);
  MotionCovariances c;
  c.encoder_translation = randomCovariance(rng, 1e-7, 1e-5);
  c.encoder_rotation = randomCovariance(rng, 1e-7, 1e-5);
  c.icp_translation = randomCovariance(rng, 1e-7, 1e-5);
  c.icp_rotation = randomCovariance(rng, 1e-7, 1e-5);
  const CovarianceMetadata meta{{"source", "square loop x5"}, {"encoder_translation_samples", "3012"}};
  const std::string path = tempPath("roundtrip.yaml");
  saveMotionCovariancesYaml(path, c, meta);
  CovarianceMetadata loaded_meta{{"stale", "x"}};
  const MotionCovariances loaded = loadMotionCovariancesYaml(path, &loaded_meta);
  EXPECT_EQ(loaded.encoder_translation, c.encoder_translation);
  EXPECT_EQ(loaded.encoder_rotation, c.encoder_rotation);
  EXPECT_EQ(loaded.icp_translation, c.icp_translation);
  EXPECT_EQ(loaded.icp_rotation, c.icp_rotation);
  EXPECT_EQ(loaded_meta, meta);

  saveMotionCovariancesYaml(path, MotionCovariances());
  EXPECT_EQ(loadMotionCovariancesYaml(path).encoder_rotation, MotionCovariances().encoder_rotation);
  std::remove(path.c_str());

  MotionCovariances bad;
  bad.icp_translation(3, 3) = -1.0;
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { saveMotionCovariancesYaml(path, bad); }, {"icp_translation"}))
      << "saving an invalid matrix";
}

TEST(MotionCovariancesYaml, ErrorsNameTheFileAndKey) {
  const MotionCovariances d;
  const std::string et = "encoder_translation: " + list36(d.encoder_translation) + "\n";
  const std::string er = "encoder_rotation: " + list36(d.encoder_rotation) + "\n";
  const std::string it = "icp_translation: " + list36(d.icp_translation) + "\n";
  const std::string ir = "icp_rotation: " + list36(d.icp_rotation) + "\n";

  expectLoadError(et + er + it, "'icp_rotation': missing");
  expectLoadError(et + er + it + "icp_rotation: [1, 2, 3]\n", "'icp_rotation': expected a list of 36 numbers");
  std::string not_number = list36(d.icp_rotation);
  not_number.replace(1, 8, "abc");
  expectLoadError(et + er + it + "icp_rotation: " + not_number + "\n", "'icp_rotation': element 0 is not a number");
  expectLoadError(et + er + it + "icp_rotation: " + list36(-d.icp_rotation) + "\n",
                  "'icp_rotation': not positive definite");
  Matrix6d asym = d.icp_rotation;
  asym(0, 5) = 1e-6;
  expectLoadError(et + er + it + "icp_rotation: " + list36(asym) + "\n", "'icp_rotation': not symmetric");
  expectLoadError(et + er + it + ir + "icp_rotaton: []\n", "'icp_rotaton': unknown key");
  expectLoadError(et + er + it + ir + "metadata: {a: [1, 2]}\n", "'metadata.a': expected a scalar");
  expectLoadError("- 1\n- 2\n", "must be a YAML map");
  expectLoadError("encoder_translation: [1, 2\n", "not valid YAML");

  // A valid hand-written file with a metadata map.
  const std::string path = tempPath("good.yaml");
  writeFile(path, et + er + it + ir + "metadata: {date: 2024-05-01, loops: 5}\n");
  CovarianceMetadata meta;
  EXPECT_NO_THROW(loadMotionCovariancesYaml(path, &meta));
  EXPECT_EQ(meta["loops"], "5");
  std::remove(path.c_str());

  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([] { loadMotionCovariancesYaml("/nonexistent/covariances.yaml"); },
                                                        {"/nonexistent/covariances.yaml"}));
}

// ---------------------------------------------------------------------------------------------
// PoseAccumulator

TEST(PoseAccumulator, SquareOfIncrementsReturnsToTheStart) {
  const Pose2D start{1.0, 2.0, 0.5};
  PoseAccumulator acc;
  acc.reset(start);
  const Vector6d side = vec6(2.0, 0, 0, 0, 0, 0);
  const Vector6d corner = vec6(0, 0, 0, 0, 0, kPi / 2);
  for (int k = 0; k < 4; ++k) {
    acc.add(side, Matrix6d::Zero());
    acc.add(corner, Matrix6d::Zero());
  }
  EXPECT_EQ(acc.increments(), 8);
  const Pose2D end = acc.planarPose();
  EXPECT_NEAR(end.x, start.x, 1e-12);
  EXPECT_NEAR(end.y, start.y, 1e-12);
  EXPECT_NEAR(normalizeAngle(end.yaw - start.yaw), 0.0, 1e-12);
  EXPECT_TRUE(acc.pose().isApprox(isometryFromPose2D(start), 1e-12));

  // The same square in small 3-D steps that pitch and then pitch back.
  acc.reset();
  for (int k = 0; k < 4; ++k) {
    for (int s = 0; s < 100; ++s) acc.add(vec6(0.02, 0, 0, 0, 0.01, 0), Matrix6d::Zero());
    for (int s = 0; s < 100; ++s) acc.add(vec6(0, 0, 0, 0, -0.01, 0), Matrix6d::Zero());
    acc.add(corner, Matrix6d::Zero());
  }
  EXPECT_LT(acc.pose().translation().head<2>().norm(), 1e-9);
  EXPECT_NEAR(acc.planarPose().yaw, 0.0, 1e-9);
  acc.reset();
  EXPECT_TRUE(acc.pose().isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(acc.increments(), 0);
}

TEST(PoseAccumulator, MapToOdomIsIdentityUntilCorrectedThenTheCorrection) {
  // Odometry integrates eq. 1 from wheel travels; the accumulator gets the same increments.
  PoseAccumulator acc;
  Pose2D odom;
  const double wb = 0.56;
  auto drive = [&](double left, double right) {
    odom = integrateArc(odom, left, right, wb);
    acc.add(incrementFromPose2D(arcIncrement(left, right, wb)), Matrix6d::Zero());
  };
  for (int k = 0; k < 50; ++k) drive(0.017, 0.018);
  Pose2D map_odom = acc.mapToOdom(odom);
  EXPECT_NEAR(map_odom.x, 0.0, 1e-12);
  EXPECT_NEAR(map_odom.y, 0.0, 1e-12);
  EXPECT_NEAR(map_odom.yaw, 0.0, 1e-12);
  EXPECT_TRUE(acc.mapToOdom(isometryFromPose2D(odom)).isApprox(Eigen::Isometry3d::Identity(), 1e-9));

  // One fused step that differs from the encoders' by a correction c: map = odom_before * e * c.
  const Pose2D odom_before = odom;
  const Pose2D e = arcIncrement(0.017, 0.018, wb);
  const Pose2D c{0.01, -0.005, 0.03};
  odom = odom * e;
  acc.add(incrementFromPose2D(e * c), Matrix6d::Zero());
  const Pose2D expected = odom_before * e * c * odom.inverse();  // = T_map_base * T_odom_base^-1
  map_odom = acc.mapToOdom(odom);
  EXPECT_NEAR(map_odom.x, expected.x, 1e-12);
  EXPECT_NEAR(map_odom.y, expected.y, 1e-12);
  EXPECT_NEAR(map_odom.yaw, expected.yaw, 1e-12);
  // Encoder-only steps after it leave map -> odom unchanged (REP-105).
  for (int k = 0; k < 30; ++k) drive(0.010, 0.017);
  const Pose2D later = acc.mapToOdom(odom);
  EXPECT_NEAR(later.x, expected.x, 1e-9);
  EXPECT_NEAR(later.y, expected.y, 1e-9);
  EXPECT_NEAR(later.yaw, expected.yaw, 1e-9);

  // A correction at the start, before any motion, is map -> odom itself.
  PoseAccumulator fresh;
  fresh.add(incrementFromPose2D(c), Matrix6d::Zero());
  const Pose2D only = fresh.mapToOdom(Pose2D{});
  EXPECT_NEAR(only.x, c.x, 1e-15);
  EXPECT_NEAR(only.y, c.y, 1e-15);
  EXPECT_NEAR(only.yaw, c.yaw, 1e-15);
}

TEST(PoseAccumulator, HeadingUncertaintyBecomesLateralUncertainty) {
  const double sigma_yaw = 0.01, d = 3.0;
  PoseAccumulator acc;
  acc.reset(Pose2D{0, 0, kPi / 2});  // facing +y: the lateral direction is map x
  acc.add(Vector6d::Zero(), diag6(0, 0, 0, 0, 0, sigma_yaw * sigma_yaw));
  acc.add(vec6(d, 0, 0, 0, 0, 0), Matrix6d::Zero());
  const Eigen::Matrix3d P = acc.planarCovariance();
  EXPECT_NEAR(P(0, 0), d * d * sigma_yaw * sigma_yaw, 1e-12);  // first order
  EXPECT_NEAR(P(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(P(2, 2), sigma_yaw * sigma_yaw, 1e-15);
  EXPECT_NEAR(P(0, 2), -d * sigma_yaw * sigma_yaw, 1e-12);  // turning left moves the end to -x
  EXPECT_THROW(acc.add(vec6(kNaN, 0, 0, 0, 0, 0), Matrix6d::Zero()), std::invalid_argument);
}

TEST(PoseAccumulator, CovarianceMatchesMonteCarloIn3D) {
  // Ten tilted increments with full parameter covariances: the first-order map covariance
  // against the spread of sampled compositions.
  std::mt19937 rng(99);
  std::vector<Vector6d> means;
  std::vector<Matrix6d> covs;
  for (int k = 0; k < 10; ++k) {
    means.push_back(vec6(0.2, 0.05, 0.01, 0.1, -0.2, 0.3));
    covs.push_back(randomCovariance(rng, 1e-7, 4e-6));
  }
  PoseAccumulator acc;
  for (int k = 0; k < 10; ++k) acc.add(means[k], covs[k]);
  const Eigen::Isometry3d mean = acc.pose();
  std::vector<Matrix6d> factors;
  for (const Matrix6d& c : covs) factors.push_back(c.llt().matrixL());

  std::normal_distribution<double> n(0.0, 1.0);
  const int N = 20000;
  Matrix6d sampled = Matrix6d::Zero();
  for (int s = 0; s < N; ++s) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int k = 0; k < 10; ++k) {
      Vector6d z;
      for (int i = 0; i < 6; ++i) z[i] = n(rng);
      T = T * isometryFromIncrement(means[k] + factors[k] * z);
    }
    // Map-axes error: position difference and the rotation vector of R R_mean^T.
    Vector6d e;
    e.head<3>() = T.translation() - mean.translation();
    const Eigen::AngleAxisd aa(T.linear() * mean.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    sampled += e * e.transpose();
  }
  sampled /= N;
  const Matrix6d predicted = acc.mapCovariance();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(predicted(i, i) / sampled(i, i), 1.0, 0.05) << "component " << i;
    for (int j = 0; j < i; ++j) {
      const double corr_p = predicted(i, j) / std::sqrt(predicted(i, i) * predicted(j, j));
      const double corr_s = sampled(i, j) / std::sqrt(sampled(i, i) * sampled(j, j));
      EXPECT_NEAR(corr_p, corr_s, 0.05) << i << "," << j;
    }
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
