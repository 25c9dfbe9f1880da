#pragma once
// Gauss-Newton normal equations of a registration at its solution, and the covariance and
// degeneracy figures derived from them.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

namespace wheelchair_nav {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Accumulates J^T W J for the residuals of source points p (source frame) against target
/// points q (target frame) at the estimate T_target_source = (R, t), with J the derivative
/// with respect to a small right-perturbation delta = (x, y, z, roll, pitch, yaw) of the
/// estimate, T_target_source * exp(delta): translation and rotation vector in the SOURCE
/// frame (for the odometry: the current camera's).
class RegistrationHessian {
 public:
  explicit RegistrationHessian(const Eigen::Isometry3d& T_target_source);
  /// From sums accumulated elsewhere (hessian: full symmetric J^T W J in this convention).
  RegistrationHessian(const Eigen::Isometry3d& T_target_source, const Matrix6d& hessian, double weighted_sse,
                      double sse, size_t residuals, size_t correspondences, double lever_arm_m);

  /// r = n . (R p + t - q), n the target normal: J = [m^T, (p x m)^T] with m = R^T n.
  void addPointToPlane(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n, double weight = 1.0);
  /// r = R p + t - q (three residuals): J = [R, -R [p]x].
  void addPointToPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double weight = 1.0);

  const Matrix6d& hessian() const { return hessian_; }  ///< J^T W J
  double weightedSquaredResiduals() const { return weighted_sse_; }  ///< sum w r^2
  double squaredResiduals() const { return sse_; }                   ///< sum r^2
  size_t residuals() const { return residuals_; }                    ///< scalar residuals
  size_t correspondences() const { return correspondences_; }
  /// Weighted RMS distance of the points from the source origin [m] (1 without points):
  /// the length that makes rotation and translation comparable.
  double leverArm() const;

 private:
  Eigen::Matrix3d R_;
  Eigen::Vector3d t_;
  Matrix6d hessian_ = Matrix6d::Zero();
  double weighted_sse_ = 0.0;
  double sse_ = 0.0;
  size_t residuals_ = 0;
  size_t correspondences_ = 0;
  double weighted_lever_sq_ = 0.0;  // sum w |p|^2
  double weight_sum_ = 0.0;         // sum w
  double fixed_lever_arm_ = 0.0;    // > 0: given by the sums constructor
};

/// What the normal equations say about the solution.
struct RegistrationUncertainty {
  Matrix6d covariance;   ///< s^2 (J^T W J)^-1, s^2 = sum w r^2 / (residuals - 6)
  /// (J^T W J) / s^2 along the determined directions, zero along the others (where the
  /// solver kept the prior): the inverse of `covariance` when all six are determined.
  Matrix6d information;
  /// Of S J^T W J S / correspondences, ascending, S = diag(1, 1, 1, 1/L, 1/L, 1/L) with L
  /// the lever arm: rotations measured as displacements at distance L, so that the six
  /// eigenvalues compare (translations and rotations alike in units of the weights per m^2).
  Vector6d hessian_eigenvalues;
  int degenerate_directions = 0; ///< of those, below ratio * the largest (the solver's test)
};

/// Eigenvalues are floored at 1e-12 of the largest (and at an absolute 1e-15) before
/// inverting, so that a degenerate direction gets a huge but finite variance.
/// With fewer than 7 residuals (or no information) the covariance is unknown_variance * I
/// and the information zero.
RegistrationUncertainty computeUncertainty(const RegistrationHessian& normal_equations, double degeneracy_ratio,
                                           double unknown_variance = 1e6);

}  // namespace wheelchair_nav
