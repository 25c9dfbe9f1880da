#pragma once
// Kinect ICP odometry (paper III-B): each depth cloud is registered against the previous
// one (or a keyframe) from a prior, giving the camera's increment ^{k_{i-1}}T_{k_i} (eq. 2)
// with a covariance from the registration, for the EKF.
#include <Eigen/Geometry>
#include <memory>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "wheelchair_nav/localization/icp/cloud_preprocessor.hpp"
#include "wheelchair_nav/localization/icp/icp_config.hpp"
#include "wheelchair_nav/localization/icp/registration_estimate.hpp"
#include "wheelchair_nav/localization/icp/registration_result.hpp"

namespace wheelchair_nav {

class OrganizedPointToPlaneRegistration;
class StockPclRegistration;

/// Not thread-safe; one instance per camera. Never throws for data: a bad frame (null,
/// empty, all-NaN, unorganised in the organised mode, too few points) gives
/// converged = false with `failure` set and T_prev_curr = the prior, and does not become a
/// target. A frame whose registration fails becomes the next target all the same (the old
/// one may simply not overlap any more).
class IcpOdometry {
 public:
  /// Throws std::invalid_argument when config.validate() fails.
  explicit IcpOdometry(const IcpConfig& config);
  ~IcpOdometry();
  IcpOdometry(const IcpOdometry&) = delete;
  IcpOdometry& operator=(const IcpOdometry&) = delete;

  /// `cloud`: camera optical frame, organised width x height of the configured intrinsics
  /// for the organised method. `prior_prev_curr`: the expected T_prev_curr (from wheel
  /// odometry; identity or the last increment without it). The first usable cloud only
  /// becomes the target: converged = false, first_frame = true.
  RegistrationResult registerCloud(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                   const Eigen::Isometry3d& prior_prev_curr);

  /// Forgets the target: the next usable cloud is a first frame again.
  void reset();

  /// New registration thresholds and target policy (live tuning); the target is kept. The
  /// method and the preprocessing stay as they were (the target was made with them). Throws
  /// std::invalid_argument, keeping the old ones, when config.validate() fails.
  void retune(const IcpConfig& config);

  const IcpConfig& config() const { return config_; }
  bool hasTarget() const { return has_target_; }

 private:
  void configureRegistration();
  RegistrationEstimate registerAgainstTarget(const PreprocessedCloud& source, const Eigen::Isometry3d& guess);
  /// Accepts or rejects the estimate and fills the pose, uncertainty and diagnostics.
  void fillResult(const RegistrationEstimate& estimate, RegistrationResult& result) const;
  void updateTarget(const PreprocessedCloud& frame, const RegistrationResult& result);

  IcpConfig config_;
  CloudPreprocessor preprocessor_;
  std::unique_ptr<OrganizedPointToPlaneRegistration> organized_;
  std::unique_ptr<StockPclRegistration> stock_;
  PreprocessedCloud target_;
  bool has_target_ = false;
  int target_age_ = 0;  ///< frames since the target was captured, minus one
  Eigen::Isometry3d T_target_prev_ = Eigen::Isometry3d::Identity();  ///< previous frame in the target's frame
};

}  // namespace wheelchair_nav
