#include "wheelchair_nav/localization/icp/organized_point_to_plane_registration.hpp"

#include <cmath>

#include "wheelchair_nav/localization/icp/organized_projection_correspondence_estimation.hpp"
#include "wheelchair_nav/localization/icp/point_to_plane_gauss_newton.hpp"

namespace wheelchair_nav {

namespace {

Eigen::Isometry3d toIsometry(const Eigen::Matrix4d& T) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = T.topLeftCorner<3, 3>();
  iso.translation() = T.topRightCorner<3, 1>();
  return iso;
}

double rotationAngle(const Eigen::Matrix4f& T) {
  const double cosine = 0.5 * (static_cast<double>(T.topLeftCorner<3, 3>().trace()) - 1.0);
  return std::acos(std::max(-1.0, std::min(1.0, cosine)));
}

}  // namespace

OrganizedPointToPlaneRegistration::OrganizedPointToPlaneRegistration()
    : projection_(new OrganizedProjectionCorrespondenceEstimation),
      gauss_newton_(new PointToPlaneGaussNewton),
      usable_(new pcl::Indices),
      coarse_(new pcl::Indices),
      moved_(new PointCloudSource),
      final_normal_equations_(new RegistrationHessian(Eigen::Isometry3d::Identity())) {
  reg_name_ = "OrganizedPointToPlaneRegistration";
  correspondence_estimation_ = projection_;
  transformation_estimation_ = gauss_newton_;
  // Projection needs no kd-tree: never let Registration::initCompute build one.
  setSearchMethodTarget(getSearchMethodTarget(), true);
  min_number_correspondences_ = 50;
}

OrganizedPointToPlaneRegistration::~OrganizedPointToPlaneRegistration() = default;

void OrganizedPointToPlaneRegistration::setTargetIntrinsics(const CameraIntrinsics& intrinsics) {
  projection_->setTargetIntrinsics(intrinsics);
}

void OrganizedPointToPlaneRegistration::setMaxNormalAngle(double radians) { projection_->setMaxNormalAngle(radians); }

void OrganizedPointToPlaneRegistration::setNoiseModel(const ResidualNoiseModel& model) {
  noise_ = model;
  gauss_newton_->setNoiseModel(model);
}

void OrganizedPointToPlaneRegistration::setDegeneracyRatio(double ratio) { gauss_newton_->setDegeneracyRatio(ratio); }

void OrganizedPointToPlaneRegistration::setConvergenceThresholds(double translation_m, double rotation_rad) {
  convergence_translation_ = translation_m;
  convergence_rotation_ = rotation_rad;
}

void OrganizedPointToPlaneRegistration::moveSource(const pcl::Indices& indices, const Eigen::Matrix4d& T) {
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  const pcl::PointNormal* in = input_->points.data();
  pcl::PointNormal* out = moved_->points.data();
  for (const pcl::index_t i : indices) {
    out[i].getVector3fMap() = R * in[i].getVector3fMap() + t;
    out[i].getNormalVector3fMap() = R * in[i].getNormalVector3fMap();
  }
}

void OrganizedPointToPlaneRegistration::computeTransformation(PointCloudSource& output, const Matrix4& guess) {
  converged_ = false;
  reached_iteration_limit_ = false;
  nr_iterations_ = 0;
  frozen_directions_ = 0;
  failure_.clear();
  final_transformation_ = guess;
  final_normal_equations_.reset(new RegistrationHessian(toIsometry(guess.cast<double>())));

  // Usable source points: finite, with a normal (edges and shadow borders have none).
  usable_->clear();
  for (const pcl::index_t i : *indices_) {
    const pcl::PointNormal& p = (*input_)[i];
    if (std::isfinite(p.x) && std::isfinite(p.normal_x)) usable_->push_back(i);
  }
  coarse_->clear();
  for (size_t k = 0; k < usable_->size(); k += static_cast<size_t>(coarse_step_)) coarse_->push_back((*usable_)[k]);
  if (usable_->size() < min_number_correspondences_) {
    failure_ = "too few source points with normals (" + std::to_string(usable_->size()) + ")";
    return;
  }
  // Only the active indices are read, always after moveSource wrote them.
  if (moved_->size() != input_->size()) moved_->points.resize(input_->size());
  projection_->setInputTarget(target_);

  Eigen::Matrix4d T = guess.cast<double>();
  bool coarse_phase = coarse_step_ > 1 && max_iterations_ > 2 && coarse_->size() >= min_number_correspondences_;
  Matrix4 step = Matrix4::Identity();
  while (nr_iterations_ < max_iterations_) {
    const pcl::IndicesPtr& active = coarse_phase ? coarse_ : usable_;
    moveSource(*active, T);
    projection_->setInputSource(moved_);
    projection_->setIndicesSource(active);
    projection_->determineCorrespondences(*correspondences_, corr_dist_threshold_);
    if (correspondences_->size() < min_number_correspondences_) {
      failure_ = "too few correspondences (" + std::to_string(correspondences_->size()) + ") at iteration " +
                 std::to_string(nr_iterations_);
      return;
    }
    gauss_newton_->estimateRigidTransformation(*moved_, projection_->matchedTargets(), *correspondences_, step);
    frozen_directions_ = gauss_newton_->lastFrozenDirections();
    T = step.cast<double>() * T;
    ++nr_iterations_;
    const bool small = step.topRightCorner<3, 1>().norm() < convergence_translation_ &&
                       rotationAngle(step) < convergence_rotation_;
    if (small) {
      if (!coarse_phase) {
        converged_ = true;
        break;
      }
      coarse_phase = false;
    }
    // Keep the last iterations for the full set (whose normal equations the result reports).
    if (coarse_phase && nr_iterations_ >= max_iterations_ - 2) coarse_phase = false;
  }
  if (!converged_) {
    reached_iteration_limit_ = true;
    converged_ = true;  // PCL's convention: the iteration limit ends a registration normally
  }
  if (!T.allFinite()) {
    converged_ = false;
    failure_ = "non-finite transformation";
    return;
  }
  final_transformation_ = T.cast<float>();

  // Normal equations at the solution: the last step's, taken on all usable points at the
  // estimate before that (tiny) step, moved from its left perturbation (in the target
  // frame) to the right one (in the source frame): delta_left = Ad_T delta_right, so
  // H_right = Ad_T^T H_left Ad_T.
  const Eigen::Isometry3d solution = toIsometry(T);
  Matrix6d adjoint = Matrix6d::Zero();
  const Eigen::Matrix3d R = solution.linear();
  const Eigen::Vector3d t = solution.translation();
  Eigen::Matrix3d t_cross;
  t_cross << 0.0, -t.z(), t.y(), t.z(), 0.0, -t.x(), -t.y(), t.x(), 0.0;
  adjoint.topLeftCorner<3, 3>() = R;
  adjoint.topRightCorner<3, 3>() = t_cross * R;
  adjoint.bottomRightCorner<3, 3>() = R;
  const size_t inliers = gauss_newton_->lastCorrespondences();
  final_normal_equations_.reset(new RegistrationHessian(
      solution, adjoint.transpose() * gauss_newton_->lastHessian() * adjoint,
      gauss_newton_->lastWeightedSquaredResiduals(), gauss_newton_->lastSquaredResiduals(), inliers, inliers,
      gauss_newton_->lastLeverArm()));

  // PCL's contract: output is the source moved by the final transformation.
  const Eigen::Matrix3f R_out = final_transformation_.topLeftCorner<3, 3>();
  const Eigen::Vector3f t_out = final_transformation_.topRightCorner<3, 1>();
  for (pcl::PointNormal& p : output.points) {
    p.getVector3fMap() = R_out * p.getVector3fMap() + t_out;
    p.getNormalVector3fMap() = R_out * p.getNormalVector3fMap();
  }
}

}  // namespace wheelchair_nav
