#pragma once
// PCL's own registrations behind one call: pcl::IterativeClosestPoint (the paper's
// point-to-point ICP), pcl::IterativeClosestPointWithNormals (point-to-plane) and
// pcl::GeneralizedIterativeClosestPoint, as the odometry's alternative methods and the
// benchmark's baselines. Their heavy templates are instantiated in this file's .cpp only.
#include <Eigen/Geometry>
#include <memory>

#include "wheelchair_nav/localization/icp/cloud_preprocessor.hpp"
#include "wheelchair_nav/localization/icp/icp_config.hpp"
#include "wheelchair_nav/localization/icp/registration_estimate.hpp"

namespace wheelchair_nav {

class StockPclRegistration {
 public:
  /// config.method must be kPointToPoint, kPointToPlane or kGeneralized (else
  /// std::invalid_argument).
  explicit StockPclRegistration(const IcpConfig& config);
  ~StockPclRegistration();
  StockPclRegistration(const StockPclRegistration&) = delete;
  StockPclRegistration& operator=(const StockPclRegistration&) = delete;

  /// Registers source against target from `guess` (T_target_source). The normal equations
  /// at the solution are rebuilt afterwards from nearest neighbours within the maximum
  /// correspondence distance (point-to-plane with target normals for kPointToPlane,
  /// point-to-point otherwise); that pass is timed in covariance_ms, not registration_ms.
  /// Passing the same target cloud again keeps PCL's kd-tree (and GICP's covariances) of it.
  RegistrationEstimate align(const PreprocessedCloud& source, const PreprocessedCloud& target,
                             const Eigen::Isometry3d& guess);

 private:
  struct PclObjects;
  /// align() with one of PCL's registrations: `usable_points(cloud)` the points it can use
  /// (`which` names them in a failure: "too few source points<which> (n)"), `add_pair` adds a
  /// nearest-neighbour pair at the solution to the normal equations. False, with
  /// estimate.failure set, when there were too few points. Defined and instantiated in the .cpp.
  template <typename Registration, typename UsablePoints, typename AddPair>
  bool alignWith(Registration& registration, UsablePoints usable_points, const char* which, AddPair add_pair,
                 const PreprocessedCloud& source, const PreprocessedCloud& target, const Eigen::Isometry3d& guess,
                 RegistrationEstimate& estimate);

  IcpConfig config_;
  std::unique_ptr<PclObjects> pcl_;
};

}  // namespace wheelchair_nav
