#include "wheelchair_nav/localization/icp/registration_hessian.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace wheelchair_nav {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

constexpr double kMinResidualVariance = 1e-12;  // (1 um)^2: noise-free data must not give s^2 = 0

}  // namespace

RegistrationHessian::RegistrationHessian(const Eigen::Isometry3d& T_target_source)
    : R_(T_target_source.linear()), t_(T_target_source.translation()) {}

RegistrationHessian::RegistrationHessian(const Eigen::Isometry3d& T_target_source, const Matrix6d& hessian,
                                         double weighted_sse, double sse, size_t residuals, size_t correspondences,
                                         double lever_arm_m)
    : R_(T_target_source.linear()),
      t_(T_target_source.translation()),
      hessian_(hessian),
      weighted_sse_(weighted_sse),
      sse_(sse),
      residuals_(residuals),
      correspondences_(correspondences),
      fixed_lever_arm_(lever_arm_m) {}

double RegistrationHessian::leverArm() const {
  if (fixed_lever_arm_ > 0.0) return fixed_lever_arm_;
  return weight_sum_ > 0.0 && weighted_lever_sq_ > 0.0 ? std::sqrt(weighted_lever_sq_ / weight_sum_) : 1.0;
}

void RegistrationHessian::addPointToPlane(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n,
                                          double weight) {
  const double r = n.dot(R_ * p + t_ - q);
  const Eigen::Vector3d m = R_.transpose() * n;
  Vector6d J;
  J << m, p.cross(m);
  hessian_.selfadjointView<Eigen::Upper>().rankUpdate(J, weight);
  weighted_sse_ += weight * r * r;
  sse_ += r * r;
  weighted_lever_sq_ += weight * p.squaredNorm();
  weight_sum_ += weight;
  ++residuals_;
  ++correspondences_;
}

void RegistrationHessian::addPointToPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double weight) {
  const Eigen::Vector3d r = R_ * p + t_ - q;
  // J = [R, -R [p]x], so J^T J = [[I, -[p]x], [[p]x, -[p]x^2]] whatever R.
  const Eigen::Matrix3d P = skew(p);
  Matrix6d block;
  block << Eigen::Matrix3d::Identity(), -P, P, -P * P;
  hessian_ += weight * block;
  weighted_sse_ += weight * r.squaredNorm();
  sse_ += r.squaredNorm();
  weighted_lever_sq_ += weight * p.squaredNorm();
  weight_sum_ += weight;
  residuals_ += 3;
  ++correspondences_;
}

RegistrationUncertainty computeUncertainty(const RegistrationHessian& normal_equations, double degeneracy_ratio,
                                           double unknown_variance) {
  RegistrationUncertainty out;
  out.covariance = unknown_variance * Matrix6d::Identity();
  out.information.setZero();
  out.hessian_eigenvalues.setZero();
  out.degenerate_directions = 6;
  // addPointToPlane fills the upper triangle only; addPointToPoint fills both.
  Matrix6d H = normal_equations.hessian();
  H.triangularView<Eigen::StrictlyLower>() = H.transpose().triangularView<Eigen::StrictlyLower>();
  const size_t n = normal_equations.residuals();
  if (n <= 6 || normal_equations.correspondences() == 0 || !H.allFinite()) return out;

  const double s2 = std::max(kMinResidualVariance, normal_equations.weightedSquaredResiduals() / static_cast<double>(n - 6));
  // In scaled unknowns (rotations as displacements at the lever arm L), H' = S H S, where the
  // eigenvalues compare (the solver's degeneracy test); back with H = S^-1 H' S^-1.
  const double lever = normal_equations.leverArm();
  Vector6d scale, unscale;
  scale << 1.0, 1.0, 1.0, 1.0 / lever, 1.0 / lever, 1.0 / lever;
  unscale = scale.cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(scale.asDiagonal() * H * scale.asDiagonal());
  if (eigen.info() != Eigen::Success) return out;
  const Vector6d mu = eigen.eigenvalues();  // ascending
  const double largest = mu(5);
  if (!(largest > 0.0)) return out;
  const double floor = std::max(1e-12 * largest, 1e-15);
  Vector6d inverse, determined;
  out.degenerate_directions = 0;
  for (int i = 0; i < 6; ++i) {
    inverse(i) = 1.0 / std::max(mu(i), floor);
    const bool solved = mu(i) >= degeneracy_ratio * largest && mu(i) > 0.0;
    determined(i) = solved ? mu(i) : 0.0;
    out.degenerate_directions += !solved;
  }
  const Matrix6d& V = eigen.eigenvectors();
  out.covariance = s2 * scale.asDiagonal() * (V * inverse.asDiagonal() * V.transpose()) * scale.asDiagonal();
  out.covariance = 0.5 * (out.covariance + out.covariance.transpose());
  // Only the determined directions carry information: the solver kept the prior along the
  // others, so a filter must not take them for a measurement.
  out.information = unscale.asDiagonal() * (V * determined.asDiagonal() * V.transpose()) * unscale.asDiagonal() / s2;
  out.information = 0.5 * (out.information + out.information.transpose());
  out.hessian_eigenvalues = mu / static_cast<double>(normal_equations.correspondences());
  return out;
}

}  // namespace wheelchair_nav
