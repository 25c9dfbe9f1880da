#pragma once
// ICP odometry of a camera mounted on the base (paper III-B): the encoder motion between two
// cloud stamps is moved into the camera frame by the extrinsic as the prior (eq. 2), and the
// registered camera motion is moved back into the base frame (eqs. 3-4), its covariance and
// information by the adjoint. Shared by the icp_odometry nodelet and the offline tools.
#include <Eigen/Geometry>
#include <optional>

#include "wheelchair_nav/localization/icp/icp_odometry.hpp"
#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {

struct BaseIncrement {
  /// false for the first usable frame and for unusable frames (nothing to publish).
  bool has_increment = false;
  /// The stamp went back (a looping bag): the track restarted with this frame.
  bool restarted = false;
  /// The prior came from odometry (else: the last increment, as for a hand-held camera).
  bool prior_from_odometry = false;
  double previous_stamp = 0.0;
  double stamp = 0.0;
  /// Base motion from previous_stamp to stamp (the prior when the registration failed).
  Eigen::Isometry3d increment = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d prior = Eigen::Isometry3d::Identity();
  Matrix6d covariance = 1e6 * Matrix6d::Identity();  ///< base frame, of `increment`
  Matrix6d information = Matrix6d::Zero();           ///< base frame
  RegistrationResult registration;                   ///< camera frame, as IcpOdometry gave it
};

/// Not thread-safe: one per camera.
class BaseFrameIcpOdometry {
 public:
  /// Throws std::invalid_argument when config.validate() fails.
  explicit BaseFrameIcpOdometry(const IcpConfig& config) : icp_(config) {}

  /// `T_odom_base`: the odometry pose at `stamp`, if known. A stamp not after the previous
  /// one restarts the track.
  BaseIncrement process(double stamp, const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                        const Eigen::Isometry3d& T_base_camera, const std::optional<Eigen::Isometry3d>& T_odom_base);

  void reset();
  bool hasPrevious() const { return has_previous_; }
  double previousStamp() const { return previous_stamp_; }
  const IcpConfig& config() const { return icp_.config(); }
  /// See IcpOdometry::retune.
  void retune(const IcpConfig& config) { icp_.retune(config); }

 private:
  IcpOdometry icp_;
  bool has_previous_ = false;
  double previous_stamp_ = 0.0;
  std::optional<Eigen::Isometry3d> previous_odom_base_;
  Eigen::Isometry3d last_increment_ = Eigen::Isometry3d::Identity();
};

}  // namespace wheelchair_nav
