// Which directions of an ICP increment the EKF measures (measured_subspace.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "six_dof_vectors.hpp"
#include "wheelchair_nav/localization/fusion/measured_subspace.hpp"

namespace wheelchair_nav {
namespace {

using test::diag6;

Vector6d fractions(const Eigen::MatrixXd& U) { return (U * U.transpose()).diagonal(); }

TEST(MeasuredSubspace, WithoutInformationEveryFusedAxis) {
  Eigen::MatrixXd U;
  ASSERT_EQ(measuredSubspace(false, Matrix6d::Zero(), FusedDirections::kAll, 1e-2, &U), "");
  EXPECT_EQ(U.cols(), 6);
  ASSERT_EQ(measuredSubspace(false, Matrix6d::Zero(), FusedDirections::kPlanar, 1e-2, &U), "");
  ASSERT_EQ(U.cols(), 3);
  const Vector6d f = fractions(U);
  for (int k : {kIncX, kIncY, kIncYaw}) EXPECT_NEAR(f[k], 1.0, 1e-12);
  for (int k : {kIncZ, kIncRoll, kIncPitch}) EXPECT_NEAR(f[k], 0.0, 1e-12);
}

TEST(MeasuredSubspace, AFloorDoesNotCrowdOutThePlanarAxes) {
  // A view dominated by the floor: z, roll and pitch determined 1000x better than x, y, yaw.
  // Over all six axes the planar ones fall below the degeneracy threshold; measured alone
  // (the floor's axes free) they are well determined.
  const Matrix6d info = diag6(1.0, 2.0, 1000.0, 3000.0, 2000.0, 4.0);
  Eigen::MatrixXd U;
  ASSERT_EQ(measuredSubspace(true, info, FusedDirections::kAll, 1e-2, &U), "");
  EXPECT_EQ(U.cols(), 3);
  EXPECT_NEAR(fractions(U)[kIncX], 0.0, 1e-12);
  ASSERT_EQ(measuredSubspace(true, info, FusedDirections::kPlanar, 1e-2, &U), "");
  EXPECT_EQ(U.cols(), 3);
  const Vector6d f = fractions(U);
  for (int k : {kIncX, kIncY, kIncYaw}) EXPECT_NEAR(f[k], 1.0, 1e-12);
}

TEST(MeasuredSubspace, PlanarInformationIsTheSchurComplement) {
  // x and pitch strongly coupled (a camera high above a wall: moving forward and pitching
  // look alike): with pitch free, x is barely determined although its own entry is large.
  Matrix6d info = diag6(100.0, 100.0, 100.0, 100.0, 100.0, 100.0);
  info(kIncX, kIncPitch) = info(kIncPitch, kIncX) = 99.99;
  Eigen::MatrixXd U;
  ASSERT_EQ(measuredSubspace(true, info, FusedDirections::kPlanar, 1e-2, &U), "");
  ASSERT_EQ(U.cols(), 2);  // 100 - 99.99^2 / 100 = 0.02 of 100: x is degenerate
  const Vector6d f = fractions(U);
  EXPECT_NEAR(f[kIncX], 0.0, 1e-12);
  EXPECT_NEAR(f[kIncY], 1.0, 1e-12);
  EXPECT_NEAR(f[kIncYaw], 1.0, 1e-12);
  // Decoupled, x is measured.
  info(kIncX, kIncPitch) = info(kIncPitch, kIncX) = 0.0;
  ASSERT_EQ(measuredSubspace(true, info, FusedDirections::kPlanar, 1e-2, &U), "");
  EXPECT_EQ(U.cols(), 3);
}

TEST(MeasuredSubspace, UndeterminedNuisanceAxesCarryNothing) {
  // The solver reports zero information where it kept the prior (here the floor's axes): the
  // pseudo-inverse leaves the planar block as it is.
  const Matrix6d info = diag6(5.0, 6.0, 0.0, 0.0, 0.0, 7.0);
  Eigen::MatrixXd U;
  ASSERT_EQ(measuredSubspace(true, info, FusedDirections::kPlanar, 1e-2, &U), "");
  EXPECT_EQ(U.cols(), 3);
}

TEST(MeasuredSubspace, NoPositiveEigenvalueIsAnError) {
  Eigen::MatrixXd U;
  EXPECT_NE(measuredSubspace(true, Matrix6d::Zero(), FusedDirections::kPlanar, 1e-2, &U), "");
  Matrix6d bad = Matrix6d::Identity();
  bad(0, 0) = std::nan("");
  EXPECT_NE(measuredSubspace(true, bad, FusedDirections::kAll, 1e-2, &U), "");
}

TEST(FusedDirections, NamesRoundTrip) {
  FusedDirections d = FusedDirections::kAll;
  ASSERT_TRUE(parseFusedDirections("planar", &d));
  EXPECT_EQ(d, FusedDirections::kPlanar);
  EXPECT_STREQ(fusedDirectionsName(d), "planar");
  EXPECT_FALSE(parseFusedDirections("xy", &d));
  EXPECT_EQ(d, FusedDirections::kPlanar);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
