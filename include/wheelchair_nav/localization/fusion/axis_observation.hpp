#pragma once
// What a registration says about one increment axis when the prediction says nothing about
// that axis: the prediction's other axes (the chair's kinematics: no sideways slip, no
// climbing) stay, so that they resolve what the registration left coupled. A wall seen as a
// thin strip constrains a mix of the turn and the sideways motion; with "no sideways motion"
// from the encoders it fixes the turn, without the encoders' say on the turn itself. The
// self-calibration learns the turn from such views without learning its own prediction back.
#include <Eigen/Core>

#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {

struct AxisObservation {
  double value = 0.0;  ///< the axis's estimate from the measurement and the other axes' prediction
  /// Its one-sigma uncertainty; +inf when the measurement leaves the axis free.
  double sigma = 0.0;
};

/// `predicted`, `predicted_covariance`: the prediction (positive definite); `H` (m x 6) and
/// `measured` (m): the measured subspace and the measurement's coordinates in it (H times the
/// measured increment), with covariance `measurement_covariance` (m x m, positive definite).
/// `axis`: 0-5 in increment order. Angles are not wrapped: give increments (small rotations).
AxisObservation observeAxisWithoutItsPrediction(const Vector6d& predicted, const Matrix6d& predicted_covariance,
                                                const Eigen::MatrixXd& H, const Eigen::VectorXd& measured,
                                                const Eigen::MatrixXd& measurement_covariance, int axis);

}  // namespace wheelchair_nav
