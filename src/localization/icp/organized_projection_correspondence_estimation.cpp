#include "wheelchair_nav/localization/icp/organized_projection_correspondence_estimation.hpp"

#include <algorithm>
#include <cmath>

namespace wheelchair_nav {

OrganizedProjectionCorrespondenceEstimation::OrganizedProjectionCorrespondenceEstimation()
    : min_normal_cosine_(static_cast<float>(std::cos(30.0 * M_PI / 180.0))) {
  corr_name_ = "OrganizedProjectionCorrespondenceEstimation";
}

void OrganizedProjectionCorrespondenceEstimation::setMaxNormalAngle(double radians) {
  min_normal_cosine_ = static_cast<float>(std::cos(radians));
}

bool OrganizedProjectionCorrespondenceEstimation::initCompute() {
  // The base would build a kd-tree on a new target; projection needs none.
  target_cloud_updated_ = false;
  if (!Base::initCompute()) return false;
  return target_->isOrganized() && static_cast<int>(target_->width) == intrinsics_.width &&
         static_cast<int>(target_->height) == intrinsics_.height;
}

bool OrganizedProjectionCorrespondenceEstimation::surfaceAt(float u, float v, pcl::PointNormal& surface) const {
  const int width = intrinsics_.width;
  const pcl::PointNormal* target = target_->points.data();
  const int u0 = static_cast<int>(u), v0 = static_cast<int>(v);  // u, v >= 0: floor
  const float fu = u - static_cast<float>(u0), fv = v - static_cast<float>(v0);
  const int nearest = (v0 + (fv >= 0.5f)) * width + u0 + (fu >= 0.5f);
  const pcl::PointNormal& q = target[nearest];
  if (!std::isfinite(q.normal_x)) return false;  // no point, or no normal there
  surface = q;
  if (u0 + 1 >= width || v0 + 1 >= intrinsics_.height) return true;
  const pcl::PointNormal* corners[4] = {&target[v0 * width + u0], &target[v0 * width + u0 + 1],
                                        &target[(v0 + 1) * width + u0], &target[(v0 + 1) * width + u0 + 1]};
  const float weights[4] = {(1.0f - fu) * (1.0f - fv), fu * (1.0f - fv), (1.0f - fu) * fv, fu * fv};
  // Blend only one smooth surface: all four with normals close to the nearest one's and
  // depths within 5 % of it (the edge-hole rule of the Kinect).
  const float depth_tolerance = 0.05f * q.z;
  Eigen::Vector3f point = Eigen::Vector3f::Zero(), normal = Eigen::Vector3f::Zero();
  for (int k = 0; k < 4; ++k) {
    const pcl::PointNormal& c = *corners[k];
    const float cosine = c.normal_x * q.normal_x + c.normal_y * q.normal_y + c.normal_z * q.normal_z;
    if (!(cosine >= min_normal_cosine_ && std::abs(c.z - q.z) <= depth_tolerance)) return true;  // NaN fails too
    point += weights[k] * c.getVector3fMap();
    normal += weights[k] * c.getNormalVector3fMap();
  }
  surface.getVector3fMap() = point;
  surface.getNormalVector3fMap() = normal.normalized();
  return true;
}

void OrganizedProjectionCorrespondenceEstimation::determineCorrespondences(pcl::Correspondences& correspondences,
                                                                           double max_distance) {
  correspondences.clear();
  matched_.clear();
  if (!initCompute()) return;
  const float fx = static_cast<float>(intrinsics_.fx), fy = static_cast<float>(intrinsics_.fy);
  const float cx = static_cast<float>(intrinsics_.cx), cy = static_cast<float>(intrinsics_.cy);
  // Within half a pixel of the outermost pixel centres.
  const float max_u = static_cast<float>(intrinsics_.width) - 0.5f, max_v = static_cast<float>(intrinsics_.height) - 0.5f;
  const float max_sq = static_cast<float>(max_distance * max_distance);
  const pcl::PointNormal* source = input_->points.data();
  correspondences.resize(indices_->size());
  matched_.resize(indices_->size());
  size_t count = 0;
  for (const pcl::index_t index : *indices_) {
    const pcl::PointNormal& p = source[index];
    if (!(p.z > 0.0f)) continue;  // behind the camera, or NaN
    const float inverse_z = 1.0f / p.z;
    const float u = fx * p.x * inverse_z + cx;
    const float v = fy * p.y * inverse_z + cy;
    if (!(u >= -0.5f && u < max_u && v >= -0.5f && v < max_v)) continue;
    pcl::PointNormal& q = matched_[count];
    if (!surfaceAt(std::max(u, 0.0f), std::max(v, 0.0f), q)) continue;
    const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
    const float distance_sq = dx * dx + dy * dy + dz * dz;
    if (!(distance_sq < max_sq)) continue;
    const float cosine = p.normal_x * q.normal_x + p.normal_y * q.normal_y + p.normal_z * q.normal_z;
    if (cosine < min_normal_cosine_) continue;  // NaN (no source normal) passes
    correspondences[count] = pcl::Correspondence(index, static_cast<pcl::index_t>(count), std::sqrt(distance_sq));
    ++count;
  }
  correspondences.resize(count);
  matched_.resize(count);
  deinitCompute();
}

void OrganizedProjectionCorrespondenceEstimation::determineReciprocalCorrespondences(
    pcl::Correspondences& correspondences, double max_distance) {
  determineCorrespondences(correspondences, max_distance);
}

}  // namespace wheelchair_nav
