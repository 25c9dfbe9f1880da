// What a registration says of one increment axis without the prediction's say on that axis
// (axis_observation.hpp): the self-calibration's teacher.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "six_dof_vectors.hpp"
#include "wheelchair_nav/localization/fusion/axis_observation.hpp"

namespace wheelchair_nav {
namespace {

using test::diag6;

Vector6d increment(double x, double y, double yaw) {
  Vector6d v = Vector6d::Zero();
  v[kIncX] = x;
  v[kIncY] = y;
  v[kIncYaw] = yaw;
  return v;
}

// A turning frame: the encoders say 0.02 rad, the registration (every axis, tight) 0.018.
TEST(AxisObservation, AFullRegistrationGivesItsOwnTurnWhateverThePredictionSays) {
  const Vector6d predicted = increment(0.001, 0.0, 0.020);
  const Vector6d measured = increment(0.001, 0.0, 0.018);
  const Matrix6d P = diag6(1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8);  // a (too) confident prediction
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd V = diag6(1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-6);
  const AxisObservation yaw = observeAxisWithoutItsPrediction(predicted, P, H, H * measured, V, kIncYaw);
  EXPECT_NEAR(yaw.value, 0.018, 1e-9);  // the prediction's 0.020 does not pull it
  EXPECT_NEAR(yaw.sigma, 1e-3, 1e-6);
  // The EKF's fused turn would have been mostly the prediction's here.
  const double fused = (0.020 / 1e-8 + 0.018 / 1e-6) / (1 / 1e-8 + 1 / 1e-6);
  EXPECT_GT(fused, 0.0199);
}

TEST(AxisObservation, TheFloorAloneLeavesTheTurnFree) {
  const Vector6d predicted = increment(0.01, 0.0, 0.02);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 6);
  H(0, kIncZ) = H(1, kIncRoll) = H(2, kIncPitch) = 1.0;
  const AxisObservation yaw = observeAxisWithoutItsPrediction(predicted, diag6(1e-6, 1e-6, 1e-8, 1e-8, 1e-8, 1e-4), H,
                                                              Eigen::Vector3d::Zero(), 1e-8 * Eigen::Matrix3d::Identity(),
                                                              kIncYaw);
  EXPECT_TRUE(std::isinf(yaw.sigma));
  EXPECT_DOUBLE_EQ(yaw.value, 0.02);
  const AxisObservation x = observeAxisWithoutItsPrediction(predicted, diag6(1e-6, 1e-6, 1e-8, 1e-8, 1e-8, 1e-4), H,
                                                            Eigen::Vector3d::Zero(), 1e-8 * Eigen::Matrix3d::Identity(),
                                                            kIncX);
  EXPECT_TRUE(std::isinf(x.sigma));
}

// A far wall seen as a strip: the registration fixes only y + L yaw (L = 3 m). The chair's
// kinematics (no sideways motion, from the encoders) turn that into the turn.
TEST(AxisObservation, NoSidewaysMotionResolvesATurnCoupledWithASideShift) {
  const double L = 3.0, true_yaw = 0.015;
  const Vector6d predicted = increment(0.0, 0.0, 0.02);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, 6);
  H(0, kIncY) = 1.0 / std::hypot(1.0, L);
  H(0, kIncYaw) = L / std::hypot(1.0, L);
  const Eigen::VectorXd z = H * increment(0.0, 0.0, true_yaw);
  const Eigen::MatrixXd V = Eigen::MatrixXd::Constant(1, 1, 1e-6);  // 1 mm along that direction
  const AxisObservation tight = observeAxisWithoutItsPrediction(predicted, diag6(1e-6, 1e-10, 1e-8, 1e-8, 1e-8, 1e-8), H,
                                                                z, V, kIncYaw);
  EXPECT_NEAR(tight.value, true_yaw, 1e-5);
  EXPECT_NEAR(tight.sigma, 1e-3 * std::hypot(1.0, L) / L, 1e-5);
  // Without the kinematics (a loose sideways prediction) the strip no longer fixes the turn.
  const AxisObservation loose = observeAxisWithoutItsPrediction(predicted, diag6(1e-6, 1.0, 1e-8, 1e-8, 1e-8, 1e-8), H,
                                                                z, V, kIncYaw);
  EXPECT_GT(loose.sigma, 0.1);
}

TEST(AxisObservation, RefusesBadArguments) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(6, 6);
  const Matrix6d P = Matrix6d::Identity();
  EXPECT_THROW(observeAxisWithoutItsPrediction(Vector6d::Zero(), P, H, Vector6d::Zero(), P, 6), std::invalid_argument);
  EXPECT_THROW(observeAxisWithoutItsPrediction(Vector6d::Zero(), P, H, Eigen::Vector3d::Zero(), P, kIncYaw),
               std::invalid_argument);
  // A prediction that is not a covariance: nothing can be said.
  const AxisObservation o =
      observeAxisWithoutItsPrediction(Vector6d::Zero(), -P, H, Vector6d::Zero(), Matrix6d(P), kIncYaw);
  EXPECT_TRUE(std::isinf(o.sigma));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
