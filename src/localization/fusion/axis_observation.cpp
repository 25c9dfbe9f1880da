#include "wheelchair_nav/localization/fusion/axis_observation.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wheelchair_nav {

AxisObservation observeAxisWithoutItsPrediction(const Vector6d& predicted, const Matrix6d& predicted_covariance,
                                                const Eigen::MatrixXd& H, const Eigen::VectorXd& measured,
                                                const Eigen::MatrixXd& measurement_covariance, int axis) {
  if (axis < 0 || axis > 5) throw std::invalid_argument("observeAxisWithoutItsPrediction: axis must be 0-5");
  const Eigen::Index m = H.rows();
  if (H.cols() != 6 || measured.size() != m || measurement_covariance.rows() != m || measurement_covariance.cols() != m)
    throw std::invalid_argument("observeAxisWithoutItsPrediction: H, measured and covariance sizes disagree");
  AxisObservation free_axis{predicted[axis], std::numeric_limits<double>::infinity()};
  std::array<int, 5> others{};
  for (int i = 0, k = 0; i < 6; ++i)
    if (i != axis) others[k++] = i;

  // The prediction's information on the other axes: the inverse of their marginal covariance.
  Eigen::Matrix<double, 5, 5> P_others;
  Eigen::Matrix<double, 5, 1> x_others;
  for (int i = 0; i < 5; ++i) {
    x_others[i] = predicted[others[i]];
    for (int j = 0; j < 5; ++j) P_others(i, j) = predicted_covariance(others[i], others[j]);
  }
  const Eigen::LLT<Eigen::Matrix<double, 5, 5>> prior(0.5 * (P_others + P_others.transpose()));
  if (prior.info() != Eigen::Success) return free_axis;
  const Eigen::Matrix<double, 5, 5> prior_information = prior.solve(Eigen::Matrix<double, 5, 5>::Identity());

  Matrix6d information = Matrix6d::Zero();
  Vector6d weighted = Vector6d::Zero();  // information times the estimate
  const Eigen::Matrix<double, 5, 1> prior_weighted = prior_information * x_others;
  for (int i = 0; i < 5; ++i) {
    weighted[others[i]] = prior_weighted[i];
    for (int j = 0; j < 5; ++j) information(others[i], others[j]) = prior_information(i, j);
  }
  if (m > 0) {
    const Eigen::LLT<Eigen::MatrixXd> noise(0.5 * (measurement_covariance + measurement_covariance.transpose()));
    if (noise.info() != Eigen::Success) return free_axis;
    information += H.transpose() * noise.solve(H);
    weighted += H.transpose() * noise.solve(measured);
  }

  // The axis's information once the other axes are estimated with it (Schur complement).
  Eigen::Matrix<double, 5, 5> information_others;
  Eigen::Matrix<double, 5, 1> coupling, weighted_others;
  for (int i = 0; i < 5; ++i) {
    coupling[i] = information(others[i], axis);
    weighted_others[i] = weighted[others[i]];
    for (int j = 0; j < 5; ++j) information_others(i, j) = information(others[i], others[j]);
  }
  const Eigen::LLT<Eigen::Matrix<double, 5, 5>> others_llt(information_others);
  if (others_llt.info() != Eigen::Success) return free_axis;
  const double schur = information(axis, axis) - coupling.dot(others_llt.solve(coupling));
  // Below this part of the axis's own information, what is left is rounding, not a measurement.
  if (!(schur > 1e-9 * information(axis, axis)) || !std::isfinite(schur)) return free_axis;
  return {(weighted[axis] - coupling.dot(others_llt.solve(weighted_others))) / schur, 1.0 / std::sqrt(schur)};
}

}  // namespace wheelchair_nav
