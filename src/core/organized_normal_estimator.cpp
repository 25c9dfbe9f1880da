#include "wheelchair_nav/core/organized_normal_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

OrganizedNormalEstimator::OrganizedNormalEstimator(Params params) : params_(params) {
  if (params_.window_radius_px < 1 || params_.sample_step < 1 || !(params_.plane_rms_floor >= 0.0) ||
      !(params_.plane_rms_per_m2 >= 0.0) || !(params_.min_half_fill > 0.0 && params_.min_half_fill <= 1.0))
    throw std::invalid_argument("OrganizedNormalEstimator: window_radius_px and sample_step must be >= 1, "
                                "plane tolerances >= 0 and min_half_fill in (0, 1]");
  radius_ = std::max(1, static_cast<int>(std::lround(static_cast<double>(params_.window_radius_px) / params_.sample_step)));
}

void OrganizedNormalEstimator::setInput(const pcl::PointCloud<pcl::PointXYZ>& cloud, double min_range,
                                        double max_range) {
  const int step = params_.sample_step;
  grid_width_ = (static_cast<int>(cloud.width) + step - 1) / step;
  grid_height_ = (static_cast<int>(cloud.height) + step - 1) / step;
  const size_t stride = static_cast<size_t>(grid_width_) + 1;
  integral_.assign(stride * (static_cast<size_t>(grid_height_) + 1), Moments{0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const double min_sq = min_range * min_range;
  const double max_sq = max_range * max_range;
  for (int r = 0; r < grid_height_; ++r) {
    Moments row{0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    const pcl::PointXYZ* points = &cloud.points[static_cast<size_t>(r) * step * cloud.width];
    const Moments* above = &integral_[static_cast<size_t>(r) * stride + 1];
    Moments* out = &integral_[static_cast<size_t>(r + 1) * stride + 1];
    for (int c = 0; c < grid_width_; ++c) {
      const pcl::PointXYZ& p = points[static_cast<size_t>(c) * step];
      const double x = p.x, y = p.y, z = p.z;
      const double range_sq = x * x + y * y + z * z;
      // NaN fails both comparisons, so missing points drop out here too.
      if (range_sq >= min_sq && range_sq <= max_sq) {
        row.x += x;
        row.y += y;
        row.z += z;
        row.xx += x * x;
        row.xy += x * y;
        row.xz += x * z;
        row.yy += y * y;
        row.yz += y * z;
        row.zz += z * z;
        ++row.count;
      }
      const Moments& a = above[c];
      out[c] = Moments{a.x + row.x,   a.y + row.y,   a.z + row.z,   a.xx + row.xx, a.xy + row.xy,
                       a.xz + row.xz, a.yy + row.yy, a.yz + row.yz, a.zz + row.zz, a.count + row.count};
    }
  }
}

OrganizedNormalEstimator::Moments OrganizedNormalEstimator::box(int c0, int r0, int c1, int r1) const {
  c0 = std::clamp(c0, 0, grid_width_);
  c1 = std::clamp(c1, 0, grid_width_);
  r0 = std::clamp(r0, 0, grid_height_);
  r1 = std::clamp(r1, 0, grid_height_);
  const size_t stride = static_cast<size_t>(grid_width_) + 1;
  const Moments& a = integral_[r0 * stride + c0];
  const Moments& b = integral_[r0 * stride + c1];
  const Moments& c = integral_[r1 * stride + c0];
  const Moments& d = integral_[r1 * stride + c1];
  return Moments{d.x - b.x - c.x + a.x,       d.y - b.y - c.y + a.y,       d.z - b.z - c.z + a.z,
                 d.xx - b.xx - c.xx + a.xx,   d.xy - b.xy - c.xy + a.xy,   d.xz - b.xz - c.xz + a.xz,
                 d.yy - b.yy - c.yy + a.yy,   d.yz - b.yz - c.yz + a.yz,   d.zz - b.zz - c.zz + a.zz,
                 d.count - b.count - c.count + a.count};
}

bool OrganizedNormalEstimator::normalAt(int u, int v, const Eigen::Vector3f& point, Eigen::Vector3f& normal) const {
  if (integral_.empty()) return false;
  const int c = u / params_.sample_step;
  const int r = v / params_.sample_step;
  const int k = radius_;
  const Moments left = box(c - k, r - k, c, r + k + 1);
  const Moments right = box(c + 1, r - k, c + k + 1, r + k + 1);
  const Moments top = box(c - k, r - k, c + k + 1, r);
  const Moments bottom = box(c - k, r + 1, c + k + 1, r + k + 1);
  const int min_count = std::max(2, static_cast<int>(std::ceil(params_.min_half_fill * k * (2 * k + 1))));
  if (left.count < min_count || right.count < min_count || top.count < min_count || bottom.count < min_count)
    return false;
  auto mean = [](const Moments& m) -> Eigen::Vector3d { return Eigen::Vector3d(m.x, m.y, m.z) / m.count; };
  const Eigen::Vector3d horizontal = mean(right) - mean(left);
  const Eigen::Vector3d vertical = mean(bottom) - mean(top);
  Eigen::Vector3d n = vertical.cross(horizontal);
  const double length = n.norm();
  if (!(length > 1e-12)) return false;
  n /= length;

  // Planarity: variance of the whole window along n, from its second moments.
  const Moments all = box(c - k, r - k, c + k + 1, r + k + 1);
  const double inv = 1.0 / all.count;
  const Eigen::Vector3d mu(all.x * inv, all.y * inv, all.z * inv);
  Eigen::Matrix3d second;
  second << all.xx, all.xy, all.xz, all.xy, all.yy, all.yz, all.xz, all.yz, all.zz;
  const Eigen::Matrix3d covariance = second * inv - mu * mu.transpose();
  const double variance_along_normal = n.dot(covariance * n);
  const double z = point.z();
  const double tolerance = params_.plane_rms_floor + params_.plane_rms_per_m2 * z * z;
  if (!(variance_along_normal <= tolerance * tolerance)) return false;

  if (n.dot(point.cast<double>()) > 0.0) n = -n;
  normal = n.cast<float>();
  return true;
}

}  // namespace wheelchair_nav
