#include "wheelchair_nav/localization/icp/icp_odometry.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/localization/icp/organized_point_to_plane_registration.hpp"
#include "wheelchair_nav/localization/icp/stock_pcl_registration.hpp"

namespace wheelchair_nav {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double rotationAngle(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle(); }

const IcpConfig& validated(const IcpConfig& config) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("IcpOdometry: " + error);
  return config;
}

}  // namespace

IcpOdometry::IcpOdometry(const IcpConfig& config) : config_(validated(config)), preprocessor_(config.preprocess) {
  configureRegistration();
}

void IcpOdometry::retune(const IcpConfig& config) {
  IcpConfig next = validated(config);
  next.method = config_.method;
  next.preprocess = config_.preprocess;
  config_ = next;
  configureRegistration();
}

void IcpOdometry::configureRegistration() {
  if (config_.method == IcpMethod::kOrganizedPointToPlane) {
    if (!organized_) organized_ = std::make_unique<OrganizedPointToPlaneRegistration>();
    organized_->setMaximumIterations(config_.max_iterations);
    organized_->setMaxCorrespondenceDistance(config_.max_correspondence_distance_m);
    organized_->setMaxNormalAngle(config_.max_normal_angle_deg * M_PI / 180.0);
    organized_->setNoiseModel(
        ResidualNoiseModel{config_.residual_sigma_floor_m, config_.residual_sigma_per_m2, config_.huber_sigmas});
    organized_->setDegeneracyRatio(config_.degeneracy_eigenvalue_ratio);
    organized_->setConvergenceThresholds(config_.convergence_translation_m, config_.convergence_rotation_rad);
    organized_->setCoarseSourceStep(config_.coarse_source_step);
    organized_->setMinimumCorrespondences(static_cast<unsigned>(config_.min_correspondences));
  } else {
    stock_ = std::make_unique<StockPclRegistration>(config_);
  }
}

IcpOdometry::~IcpOdometry() = default;

void IcpOdometry::reset() {
  target_ = PreprocessedCloud();
  has_target_ = false;
  target_age_ = 0;
  T_target_prev_.setIdentity();
}

RegistrationResult IcpOdometry::registerCloud(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                              const Eigen::Isometry3d& prior_prev_curr) {
  RegistrationResult result;
  const bool prior_finite = prior_prev_curr.matrix().allFinite();
  const Eigen::Isometry3d prior = prior_finite ? prior_prev_curr : Eigen::Isometry3d::Identity();
  result.T_prev_curr = prior;
  result.T_target_curr = T_target_prev_ * prior;
  result.keyframe_target = has_target_ && target_age_ > 0;
  result.target_points = has_target_ ? target_.valid_points : 0;
  // A frame that cannot be used: the odometry moves on by the prior, the target stays.
  auto skip = [&](const std::string& why) {
    result.failure = why;
    if (has_target_) {
      T_target_prev_ = T_target_prev_ * prior;
      ++target_age_;
    }
    return result;
  };
  if (!prior_finite) return skip("non-finite prior");
  if (!cloud) return skip("null cloud");
  result.input_points = cloud->size();
  if (cloud->empty()) return skip("empty cloud");
  if (config_.method == IcpMethod::kOrganizedPointToPlane && !cloud->isOrganized())
    return skip("cloud is not organised (height 1): the organized method needs a pixel grid");

  const Clock::time_point start = Clock::now();
  PreprocessedCloud frame = preprocessor_.process(*cloud);
  result.preprocess_ms = millisecondsSince(start);
  result.source_points = config_.method == IcpMethod::kPointToPoint || config_.method == IcpMethod::kGeneralized
                             ? frame.valid_points
                             : frame.normal_points;
  if (!frame.failure.empty()) return skip("preprocessing: " + frame.failure);
  if (result.source_points < static_cast<size_t>(config_.min_correspondences))
    return skip("too few points after preprocessing (" + std::to_string(result.source_points) + ", need " +
                std::to_string(config_.min_correspondences) + ")");

  if (!has_target_) {
    result.first_frame = true;
    result.new_keyframe = true;
    result.T_target_curr.setIdentity();
    target_ = std::move(frame);
    has_target_ = true;
    target_age_ = 0;
    T_target_prev_.setIdentity();
    return result;
  }

  const Clock::time_point registration_start = Clock::now();
  const RegistrationEstimate estimate = registerAgainstTarget(frame, T_target_prev_ * prior);
  result.registration_ms =
      organized_ ? millisecondsSince(registration_start) : estimate.registration_ms;  // stock: align only
  result.covariance_ms = estimate.covariance_ms;
  fillResult(estimate, result);
  updateTarget(frame, result);
  result.new_keyframe = target_.cloud == frame.cloud;
  return result;
}

RegistrationEstimate IcpOdometry::registerAgainstTarget(const PreprocessedCloud& source,
                                                        const Eigen::Isometry3d& guess) {
  if (stock_) return stock_->align(source, target_, guess);
  RegistrationEstimate estimate;
  estimate.T_target_source = guess;
  if (!source.organized || !target_.organized) {
    estimate.failure = "the organized method needs organised source and target";
    return estimate;
  }
  organized_->setInputSource(source.cloud);
  organized_->setInputTarget(target_.cloud);
  organized_->setTargetIntrinsics(target_.intrinsics);
  pcl::PointCloud<pcl::PointNormal> aligned;
  organized_->align(aligned, guess.matrix().cast<float>());
  estimate.converged = organized_->hasConverged();
  estimate.failure = organized_->failure();
  const Eigen::Matrix4f T = organized_->getFinalTransformation();
  estimate.T_target_source.linear() = T.topLeftCorner<3, 3>().cast<double>();
  estimate.T_target_source.translation() = T.topRightCorner<3, 1>().cast<double>();
  estimate.iterations = organized_->iterations();
  estimate.normal_equations = organized_->finalNormalEquations();
  estimate.source_points = organized_->usableSourcePoints();
  estimate.inliers = estimate.normal_equations.correspondences();
  if (estimate.inliers > 0)
    estimate.fitness = estimate.normal_equations.squaredResiduals() / static_cast<double>(estimate.inliers);
  return estimate;
}

void IcpOdometry::fillResult(const RegistrationEstimate& estimate, RegistrationResult& result) const {
  result.iterations = estimate.iterations;
  result.source_points = estimate.source_points;
  result.inliers = estimate.inliers;
  result.fitness = estimate.fitness;
  result.inlier_ratio =
      estimate.source_points > 0 ? static_cast<double>(estimate.inliers) / static_cast<double>(estimate.source_points) : 0.0;
  std::ostringstream why;
  if (!estimate.converged) {
    why << (estimate.failure.empty() ? "registration did not converge" : estimate.failure);
  } else if (estimate.inliers < static_cast<size_t>(config_.min_correspondences)) {
    why << "too few inliers at the solution (" << estimate.inliers << ", need " << config_.min_correspondences << ")";
  } else if (result.inlier_ratio < config_.min_inlier_ratio) {
    why << "inlier ratio " << result.inlier_ratio << " below " << config_.min_inlier_ratio;
  }
  result.failure = why.str();
  if (!result.failure.empty()) return;  // pose stays the prior, covariance "unknown"

  const RegistrationUncertainty uncertainty =
      computeUncertainty(estimate.normal_equations, config_.degeneracy_eigenvalue_ratio);
  if (!uncertainty.covariance.allFinite() || !uncertainty.information.allFinite()) {
    result.failure = "non-finite covariance";
    return;
  }
  result.converged = true;
  result.T_target_curr = estimate.T_target_source;
  result.T_prev_curr = T_target_prev_.inverse() * estimate.T_target_source;
  result.covariance = uncertainty.covariance;
  result.information = uncertainty.information;
  result.hessian_eigenvalues = uncertainty.hessian_eigenvalues;
  result.degenerate_directions = uncertainty.degenerate_directions;
}

void IcpOdometry::updateTarget(const PreprocessedCloud& frame, const RegistrationResult& result) {
  const bool keep_keyframe = config_.target == IcpTarget::kKeyframe && result.converged &&
                             result.T_target_curr.translation().norm() <= config_.keyframe_distance_m &&
                             rotationAngle(result.T_target_curr) <= config_.keyframe_angle_deg * M_PI / 180.0;
  if (keep_keyframe) {
    T_target_prev_ = result.T_target_curr;
    ++target_age_;
    return;
  }
  target_ = frame;
  target_age_ = 0;
  T_target_prev_.setIdentity();
}

}  // namespace wheelchair_nav
