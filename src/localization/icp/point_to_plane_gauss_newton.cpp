#include "wheelchair_nav/localization/icp/point_to_plane_gauss_newton.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

namespace wheelchair_nav {

template <typename PairAt>
void PointToPlaneGaussNewton::solve(size_t count, const pcl::PointCloud<pcl::PointNormal>& src,
                                    const pcl::PointCloud<pcl::PointNormal>& tgt, PairAt pair_at,
                                    Matrix4& transformation_matrix) const {
  transformation_matrix.setIdentity();
  last_frozen_directions_ = 6;
  // Upper triangle of J^T W J and J^T W r, accumulated by hand: Eigen's rank updates of
  // fixed 6x6 matrices are several times slower in this loop.
  double h[21] = {0.0};
  double g[6] = {0.0};
  double weighted_sse = 0.0, sse = 0.0, weighted_lever_sq = 0.0, weight_sum = 0.0;
  size_t used = 0;
  for (size_t k = 0; k < count; ++k) {
    const std::pair<int, int> pair = pair_at(k);
    const pcl::PointNormal& p = src[pair.first];
    const pcl::PointNormal& q = tgt[pair.second];
    const double nx = q.normal_x, ny = q.normal_y, nz = q.normal_z;
    const double px = p.x, py = p.y, pz = p.z;
    const double r = nx * (px - q.x) + ny * (py - q.y) + nz * (pz - q.z);
    if (!std::isfinite(r)) continue;
    // Rotation lever arm: the midpoint of p and q, not p. The residual carries the depth
    // noise of both points; with p alone the lever would share p's noise with r and
    // E[J r] != 0 at the true pose (a rotation bias wherever rays meet surfaces obliquely),
    // with the midpoint the two noises' contributions cancel.
    const double mx = 0.5 * (px + q.x), my = 0.5 * (py + q.y), mz = 0.5 * (pz + q.z);
    const double J[6] = {nx, ny, nz, my * nz - mz * ny, mz * nx - mx * nz, mx * ny - my * nx};
    const double w = noise_.weight(r, q.z);
    weighted_sse += w * r * r;
    sse += r * r;
    weighted_lever_sq += w * (mx * mx + my * my + mz * mz);
    weight_sum += w;
    int e = 0;
    for (int i = 0; i < 6; ++i) {
      const double wj = w * J[i];
      g[i] += wj * r;
      for (int j = i; j < 6; ++j) h[e++] += wj * J[j];
    }
    ++used;
  }
  Eigen::Matrix<double, 6, 6> H;
  Eigen::Matrix<double, 6, 1> gradient;
  int e = 0;
  for (int i = 0; i < 6; ++i) {
    gradient(i) = g[i];
    for (int j = i; j < 6; ++j) H(i, j) = H(j, i) = h[e++];
  }
  last_correspondences_ = used;
  last_hessian_ = H;
  last_weighted_sse_ = weighted_sse;
  last_sse_ = sse;
  last_lever_arm_ = weight_sum > 0.0 && weighted_lever_sq > 0.0 ? std::sqrt(weighted_lever_sq / weight_sum) : 1.0;
  if (used < 6) return;
  // Solve in scaled unknowns (v, L omega): H' = S H S, g' = S g, delta = S delta'.
  Eigen::Matrix<double, 6, 1> scale;
  const double lever = last_lever_arm_;
  scale << 1.0, 1.0, 1.0, 1.0 / lever, 1.0 / lever, 1.0 / lever;
  H = scale.asDiagonal() * H * scale.asDiagonal();
  gradient = scale.cwiseProduct(gradient);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(H);
  if (eigen.info() != Eigen::Success) return;
  const double largest = eigen.eigenvalues()(5);
  if (!(largest > 0.0)) return;
  Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
  int frozen = 0;
  for (int i = 0; i < 6; ++i) {
    const double lambda = eigen.eigenvalues()(i);
    if (lambda < degeneracy_ratio_ * largest || !(lambda > 0.0)) {
      ++frozen;
      continue;
    }
    const Eigen::Matrix<double, 6, 1> direction = eigen.eigenvectors().col(i);
    delta -= direction * (direction.dot(gradient) / lambda);
  }
  last_frozen_directions_ = frozen;
  delta = scale.cwiseProduct(delta);
  if (!delta.allFinite()) return;
  const Eigen::Vector3d omega = delta.tail<3>();
  const double angle = omega.norm();
  Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
  if (angle > 0.0) step.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
  step.topRightCorner<3, 1>() = delta.head<3>();
  transformation_matrix = step.cast<float>();
}

void PointToPlaneGaussNewton::estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                                          const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                                          Matrix4& transformation_matrix) const {
  const size_t count = std::min(cloud_src.size(), cloud_tgt.size());
  solve(count, cloud_src, cloud_tgt, [](size_t k) { return std::make_pair(static_cast<int>(k), static_cast<int>(k)); },
        transformation_matrix);
}

void PointToPlaneGaussNewton::estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                                          const pcl::Indices& indices_src,
                                                          const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                                          Matrix4& transformation_matrix) const {
  const size_t count = std::min(indices_src.size(), cloud_tgt.size());
  solve(count, cloud_src, cloud_tgt,
        [&](size_t k) { return std::make_pair(static_cast<int>(indices_src[k]), static_cast<int>(k)); },
        transformation_matrix);
}

void PointToPlaneGaussNewton::estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                                          const pcl::Indices& indices_src,
                                                          const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                                          const pcl::Indices& indices_tgt,
                                                          Matrix4& transformation_matrix) const {
  const size_t count = std::min(indices_src.size(), indices_tgt.size());
  solve(count, cloud_src, cloud_tgt,
        [&](size_t k) { return std::make_pair(static_cast<int>(indices_src[k]), static_cast<int>(indices_tgt[k])); },
        transformation_matrix);
}

void PointToPlaneGaussNewton::estimateRigidTransformation(const pcl::PointCloud<pcl::PointNormal>& cloud_src,
                                                          const pcl::PointCloud<pcl::PointNormal>& cloud_tgt,
                                                          const pcl::Correspondences& correspondences,
                                                          Matrix4& transformation_matrix) const {
  solve(correspondences.size(), cloud_src, cloud_tgt,
        [&](size_t k) { return std::make_pair(correspondences[k].index_query, correspondences[k].index_match); },
        transformation_matrix);
}

}  // namespace wheelchair_nav
