#include "wheelchair_nav/localization/icp/cloud_preprocessor.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "wheelchair_nav/localization/icp/organized_normal_estimator.hpp"

namespace wheelchair_nav {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

pcl::PointNormal missingPoint() {
  pcl::PointNormal p;
  p.x = p.y = p.z = kNaN;
  p.normal_x = p.normal_y = p.normal_z = kNaN;
  p.curvature = 0.0f;
  return p;
}

OrganizedNormalEstimator::Params normalParams(const PreprocessConfig& config) {
  OrganizedNormalEstimator::Params params;
  params.window_radius_px = config.normal_window_radius_px;
  // Half the output stride: windows keep several samples per output pixel at little cost.
  params.sample_step = config.downsample == DownsampleMode::kOrganizedStride ? std::max(1, config.stride / 2) : 1;
  params.plane_rms_floor = config.normal_plane_rms_floor_m;
  params.plane_rms_per_m2 = config.normal_plane_rms_per_m2;
  return params;
}

/// Drops the normals of grid points whose normal differs from a 4-neighbour's by more than
/// acos(min_cosine); returns how many.
size_t dropCreaseNormals(pcl::PointCloud<pcl::PointNormal>& grid, double min_cosine) {
  const int width = static_cast<int>(grid.width), height = static_cast<int>(grid.height);
  std::vector<uint8_t> crease(grid.size(), 0);
  const float threshold = static_cast<float>(min_cosine);
  auto disagree = [&](size_t a, size_t b) {
    const pcl::PointNormal& p = grid.points[a];
    const pcl::PointNormal& q = grid.points[b];
    // Only between two normals: a missing neighbour is no evidence of a crease.
    return p.normal_x * q.normal_x + p.normal_y * q.normal_y + p.normal_z * q.normal_z < threshold;  // NaN: false
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = static_cast<size_t>(v) * width + u;
      if (u + 1 < width && disagree(i, i + 1)) crease[i] = crease[i + 1] = 1;
      if (v + 1 < height && disagree(i, i + width)) crease[i] = crease[i + width] = 1;
    }
  }
  size_t dropped = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!crease[i] || !std::isfinite(grid.points[i].normal_x)) continue;
    grid.points[i].normal_x = grid.points[i].normal_y = grid.points[i].normal_z = kNaN;
    ++dropped;
  }
  return dropped;
}

}  // namespace

CloudPreprocessor::CloudPreprocessor(const PreprocessConfig& config) : config_(config) {
  const std::string error = config_.validate();
  if (!error.empty()) throw std::invalid_argument("CloudPreprocessor: " + error);
  normal_estimator_ = std::make_unique<OrganizedNormalEstimator>(normalParams(config_));
}

CloudPreprocessor::~CloudPreprocessor() = default;

PreprocessedCloud CloudPreprocessor::process(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  if (cloud.empty()) {
    PreprocessedCloud out;
    out.cloud.reset(new pcl::PointCloud<pcl::PointNormal>);
    out.failure = "empty cloud";
    return out;
  }
  if (config_.downsample == DownsampleMode::kOrganizedStride) return processOrganized(cloud, config_.stride);
  if (config_.downsample == DownsampleMode::kNone && cloud.isOrganized()) return processOrganized(cloud, 1);
  return processUnorganized(cloud);
}

PreprocessedCloud CloudPreprocessor::processOrganized(const pcl::PointCloud<pcl::PointXYZ>& cloud, int stride) {
  PreprocessedCloud out;
  out.cloud.reset(new pcl::PointCloud<pcl::PointNormal>);
  out.input_points = cloud.size();
  const CameraIntrinsics& k = config_.intrinsics;
  if (!cloud.isOrganized()) {
    out.failure = "cloud is not organised (height 1); organised preprocessing needs a pixel grid";
    return out;
  }
  if (static_cast<int>(cloud.width) != k.width || static_cast<int>(cloud.height) != k.height) {
    out.failure = "cloud is " + std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
                  " but the intrinsics are for " + std::to_string(k.width) + "x" + std::to_string(k.height);
    return out;
  }
  // Grid pixel (i, j) is input pixel (stride * i, stride * j): u = fx x / z + cx becomes
  // i = (fx / stride) x / z + cx / stride.
  out.organized = true;
  out.intrinsics.width = (k.width + stride - 1) / stride;
  out.intrinsics.height = (k.height + stride - 1) / stride;
  out.intrinsics.fx = k.fx / stride;
  out.intrinsics.fy = k.fy / stride;
  out.intrinsics.cx = k.cx / stride;
  out.intrinsics.cy = k.cy / stride;
  pcl::PointCloud<pcl::PointNormal>& grid = *out.cloud;
  grid.width = static_cast<uint32_t>(out.intrinsics.width);
  grid.height = static_cast<uint32_t>(out.intrinsics.height);
  grid.is_dense = false;
  grid.points.assign(static_cast<size_t>(grid.width) * grid.height, missingPoint());

  const double min_sq = config_.min_range_m * config_.min_range_m;
  const double max_sq = config_.max_range_m * config_.max_range_m;
  if (config_.compute_normals) {
    normal_estimator_->setInput(cloud, config_.min_range_m, config_.max_range_m);
    out.finite_points = normal_estimator_->validSamples();
  }
  for (uint32_t j = 0; j < grid.height; ++j) {
    const int v = static_cast<int>(j) * stride;
    for (uint32_t i = 0; i < grid.width; ++i) {
      const int u = static_cast<int>(i) * stride;
      const pcl::PointXYZ& p = cloud.points[static_cast<size_t>(v) * cloud.width + u];
      const double range_sq = static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y + static_cast<double>(p.z) * p.z;
      if (!(range_sq >= min_sq && range_sq <= max_sq)) continue;
      pcl::PointNormal& q = grid.points[static_cast<size_t>(j) * grid.width + i];
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      ++out.valid_points;
      if (!config_.compute_normals) {
        ++out.finite_points;
        continue;
      }
      Eigen::Vector3f normal;
      if (normal_estimator_->normalAt(u, v, p.getVector3fMap(), normal)) {
        q.normal_x = normal.x();
        q.normal_y = normal.y();
        q.normal_z = normal.z();
        ++out.normal_points;
      }
    }
  }
  if (config_.compute_normals && config_.normal_max_neighbour_angle_deg > 0.0)
    out.normal_points -= dropCreaseNormals(grid, std::cos(config_.normal_max_neighbour_angle_deg * M_PI / 180.0));
  if (out.valid_points == 0) out.failure = "no finite point within the range limits";
  return out;
}

PreprocessedCloud CloudPreprocessor::processUnorganized(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  PreprocessedCloud out;
  out.cloud.reset(new pcl::PointCloud<pcl::PointNormal>);
  out.input_points = cloud.size();
  pcl::PointCloud<pcl::PointXYZ>::Ptr kept(new pcl::PointCloud<pcl::PointXYZ>);
  kept->reserve(cloud.size());
  const double min_sq = config_.min_range_m * config_.min_range_m;
  const double max_sq = config_.max_range_m * config_.max_range_m;
  for (const pcl::PointXYZ& p : cloud.points) {
    const double range_sq = static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y + static_cast<double>(p.z) * p.z;
    if (range_sq >= min_sq && range_sq <= max_sq) kept->push_back(p);
  }
  out.finite_points = kept->size();
  if (kept->empty()) {
    out.failure = "no finite point within the range limits";
    return out;
  }
  if (config_.downsample == DownsampleMode::kVoxel) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const float leaf = static_cast<float>(config_.voxel_size_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(kept);
    pcl::PointCloud<pcl::PointXYZ>::Ptr centroids(new pcl::PointCloud<pcl::PointXYZ>);
    grid.filter(*centroids);
    kept = centroids;
  }
  pcl::PointCloud<pcl::Normal> normals;
  if (config_.compute_normals && kept->size() >= 3) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(kept);
    estimation.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    estimation.setKSearch(std::min<int>(config_.normal_k_neighbours, static_cast<int>(kept->size())));
    estimation.setViewPoint(0.0f, 0.0f, 0.0f);  // the sensor: normals face it
    estimation.compute(normals);
  }
  pcl::PointCloud<pcl::PointNormal>& list = *out.cloud;
  list.points.resize(kept->size(), missingPoint());
  list.width = static_cast<uint32_t>(kept->size());
  list.height = 1;
  list.is_dense = true;
  for (size_t i = 0; i < kept->size(); ++i) {
    pcl::PointNormal& q = list.points[i];
    q.x = (*kept)[i].x;
    q.y = (*kept)[i].y;
    q.z = (*kept)[i].z;
    if (i < normals.size() && std::isfinite(normals[i].normal_x)) {
      q.normal_x = normals[i].normal_x;
      q.normal_y = normals[i].normal_y;
      q.normal_z = normals[i].normal_z;
      q.curvature = normals[i].curvature;
      ++out.normal_points;
    }
  }
  out.valid_points = list.size();
  return out;
}

}  // namespace wheelchair_nav
