#pragma once
// The ICP-updated odometry (paper IV-B): the fused local increments composed into the pose of
// the base in the map frame, with a first-order covariance, and the map -> odom correction
// that ROS publishes for it (REP-105: between corrections map -> base_link follows the
// encoders' odom -> base_link, and each correction moves only map -> odom).
#include <Eigen/Geometry>

#include "wheelchair_nav/common/increment.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// Covariances here are of a right (body-frame) perturbation T = T_mean * exp(xi),
/// xi = (rho, phi): rho a translation [m] and phi a small rotation vector [rad], both along the
/// base's own axes. Increment covariances come in increment parameters (x y z roll pitch yaw of
/// the increment, as from IncrementEkf) and are converted to that form on add().
class PoseAccumulator {
 public:
  explicit PoseAccumulator(const Eigen::Isometry3d& start = Eigen::Isometry3d::Identity(),
                           const Matrix6d& start_covariance = Matrix6d::Zero());

  /// Restart at `start` (the map pose of the base) with the given covariance.
  void reset(const Eigen::Isometry3d& start = Eigen::Isometry3d::Identity(),
             const Matrix6d& start_covariance = Matrix6d::Zero());
  void reset(const Pose2D& start) { reset(isometryFromPose2D(start)); }

  /// T_map_base <- T_map_base * increment, and
  /// Sigma <- Ad(inc^-1) Sigma Ad(inc^-1)^T + J Sigma_inc J^T (J: increment parameters to a
  /// body perturbation of the new pose). Throws std::invalid_argument on non-finite input.
  void add(const Vector6d& increment, const Matrix6d& increment_covariance);
  void add(const FusionResult& step) { add(step.increment, step.covariance); }

  /// T_map_base: where the corrected odometry puts the base.
  const Eigen::Isometry3d& pose() const { return pose_; }
  /// Its projection onto the floor (x, y, heading).
  Pose2D planarPose() const { return planarProjection(pose_); }

  /// Body-frame covariance (see the class comment), order rho then phi.
  const Matrix6d& covariance() const { return covariance_; }
  /// The same as position along the map axes and small rotations about the map axes, the
  /// convention of geometry_msgs/PoseWithCovariance (x y z, then rotations about X Y Z).
  Matrix6d mapCovariance() const;
  /// (x, y, yaw) rows and columns of mapCovariance().
  Eigen::Matrix3d planarCovariance() const;

  /// T_map_odom = T_map_base(t) * T_odom_base(t)^-1 for the encoder odometry's pose at the
  /// stamp of the last add(). Identity while the fused increments equal the encoder ones.
  Eigen::Isometry3d mapToOdom(const Eigen::Isometry3d& T_odom_base) const;
  Pose2D mapToOdom(const Pose2D& odom_base) const;

  /// Increments added since the last reset.
  int increments() const { return increments_; }

 private:
  Eigen::Isometry3d pose_;
  Matrix6d covariance_;
  int increments_ = 0;
};

}  // namespace wheelchair_nav
