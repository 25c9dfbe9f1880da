#include "wheelchair_nav/localization/icp/stock_pcl_registration.hpp"

#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

namespace {

/// PCL keeps the iteration count protected; this only reads it.
template <typename PclRegistration>
struct Counted : PclRegistration {
  int iterations() const { return this->nr_iterations_; }
};

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

pcl::PointCloud<pcl::PointXYZ>::Ptr finitePoints(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  out->reserve(cloud.size());
  for (const pcl::PointNormal& p : cloud.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) out->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  return out;
}

pcl::PointCloud<pcl::PointNormal>::Ptr pointsWithNormals(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->reserve(cloud.size());
  for (const pcl::PointNormal& p : cloud.points)
    if (std::isfinite(p.x) && std::isfinite(p.normal_x)) out->push_back(p);
  return out;
}

Eigen::Isometry3d toIsometry(const Eigen::Matrix4f& T) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = T.topLeftCorner<3, 3>().cast<double>();
  iso.translation() = T.topRightCorner<3, 1>().cast<double>();
  return iso;
}

}  // namespace

struct StockPclRegistration::PclObjects {
  Counted<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> point_to_point;
  Counted<pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal>> point_to_plane;
  Counted<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> generalized;
  pcl::PointCloud<pcl::PointNormal>::ConstPtr last_target;  // held, so its address identifies it
};

StockPclRegistration::StockPclRegistration(const IcpConfig& config) : config_(config), pcl_(new PclObjects) {
  if (config.method == IcpMethod::kOrganizedPointToPlane)
    throw std::invalid_argument("StockPclRegistration: the organized method is not a stock PCL registration");
  auto configure = [&](auto& registration) {
    registration.setMaximumIterations(config.max_iterations);
    registration.setMaxCorrespondenceDistance(config.max_correspondence_distance_m);
    if (config.transformation_epsilon > 0.0) registration.setTransformationEpsilon(config.transformation_epsilon);
    registration.setEuclideanFitnessEpsilon(config.euclidean_fitness_epsilon);
  };
  configure(pcl_->point_to_point);
  configure(pcl_->point_to_plane);
  configure(pcl_->generalized);
  pcl_->generalized.setCorrespondenceRandomness(config.gicp_k_correspondences);
}

StockPclRegistration::~StockPclRegistration() = default;

template <typename Registration, typename UsablePoints, typename AddPair>
bool StockPclRegistration::alignWith(Registration& registration, UsablePoints usable_points, const char* which,
                                     AddPair add_pair, const PreprocessedCloud& source,
                                     const PreprocessedCloud& target, const Eigen::Isometry3d& guess,
                                     RegistrationEstimate& estimate) {
  const size_t min_points = static_cast<size_t>(config_.min_correspondences);
  const auto source_points = usable_points(*source.cloud);
  estimate.source_points = source_points->size();
  if (target.cloud != pcl_->last_target) {
    const auto target_points = usable_points(*target.cloud);
    if (target_points->size() < min_points) {
      estimate.failure = "too few target points" + std::string(which) + " (" + std::to_string(target_points->size()) + ")";
      return false;
    }
    registration.setInputTarget(target_points);
    pcl_->last_target = target.cloud;
  }
  if (source_points->size() < min_points) {
    estimate.failure = "too few source points" + std::string(which) + " (" + std::to_string(source_points->size()) + ")";
    return false;
  }
  registration.setInputSource(source_points);
  typename Registration::PointCloudSource aligned;
  const Clock::time_point start = Clock::now();
  registration.align(aligned, guess.matrix().cast<float>());
  estimate.registration_ms = millisecondsSince(start);
  estimate.converged = registration.hasConverged();
  estimate.iterations = registration.iterations();
  estimate.T_target_source = toIsometry(registration.getFinalTransformation());

  const Clock::time_point covariance_start = Clock::now();
  const auto tree = registration.getSearchMethodTarget();
  const auto& target_points = *registration.getInputTarget();
  const double max_sq = config_.max_correspondence_distance_m * config_.max_correspondence_distance_m;
  estimate.normal_equations = RegistrationHessian(estimate.T_target_source);
  pcl::Indices index(1);
  std::vector<float> distance_sq(1);
  for (size_t i = 0; i < source_points->size(); ++i) {
    if (tree->nearestKSearch(aligned[i], 1, index, distance_sq) < 1 || distance_sq[0] > max_sq) continue;
    add_pair(estimate.normal_equations, (*source_points)[i], target_points[index[0]]);
  }
  estimate.covariance_ms = millisecondsSince(covariance_start);
  return true;
}

RegistrationEstimate StockPclRegistration::align(const PreprocessedCloud& source, const PreprocessedCloud& target,
                                                 const Eigen::Isometry3d& guess) {
  RegistrationEstimate estimate;
  estimate.T_target_source = guess;
  const auto point_to_plane = [](RegistrationHessian& equations, const pcl::PointNormal& p, const pcl::PointNormal& q) {
    equations.addPointToPlane(p.getVector3fMap().cast<double>(), q.getVector3fMap().cast<double>(),
                              q.getNormalVector3fMap().cast<double>());
  };
  const auto point_to_point = [](RegistrationHessian& equations, const pcl::PointXYZ& p, const pcl::PointXYZ& q) {
    equations.addPointToPoint(p.getVector3fMap().cast<double>(), q.getVector3fMap().cast<double>());
  };
  bool registered = false;
  if (config_.method == IcpMethod::kPointToPlane)
    registered = alignWith(pcl_->point_to_plane, pointsWithNormals, " with normals", point_to_plane, source, target,
                           guess, estimate);
  else if (config_.method == IcpMethod::kGeneralized)
    registered = alignWith(pcl_->generalized, finitePoints, "", point_to_point, source, target, guess, estimate);
  else
    registered = alignWith(pcl_->point_to_point, finitePoints, "", point_to_point, source, target, guess, estimate);
  if (!registered) return estimate;
  estimate.inliers = estimate.normal_equations.correspondences();
  if (estimate.inliers > 0)
    estimate.fitness = estimate.normal_equations.squaredResiduals() / static_cast<double>(estimate.inliers);
  if (!estimate.T_target_source.matrix().allFinite()) {
    estimate.converged = false;
    estimate.T_target_source = guess;
    estimate.failure = "non-finite transformation";
  } else if (!estimate.converged) {
    estimate.failure = "PCL registration did not converge";
  }
  return estimate;
}

}  // namespace wheelchair_nav
