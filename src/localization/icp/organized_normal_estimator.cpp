#include "wheelchair_nav/localization/icp/organized_normal_estimator.hpp"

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
  // Reused from frame to frame: only the zero first row and column need setting.
  first_.resize(stride * (static_cast<size_t>(grid_height_) + 1));
  second_.resize(first_.size());
  for (size_t c = 0; c < stride; ++c) {
    first_[c] = FirstMoments{0, 0, 0, 0};
    second_[c] = SecondMoments{0, 0, 0, 0, 0, 0};
  }
  const double min_sq = min_range * min_range;
  const double max_sq = max_range * max_range;
  for (int r = 0; r < grid_height_; ++r) {
    FirstMoments row{0, 0, 0, 0};
    SecondMoments row2{0, 0, 0, 0, 0, 0};
    const pcl::PointXYZ* points = &cloud.points[static_cast<size_t>(r) * step * cloud.width];
    const size_t above = static_cast<size_t>(r) * stride;
    const size_t here = above + stride;
    first_[here] = FirstMoments{0, 0, 0, 0};
    second_[here] = SecondMoments{0, 0, 0, 0, 0, 0};
    for (int c = 0; c < grid_width_; ++c) {
      const pcl::PointXYZ& p = points[static_cast<size_t>(c) * step];
      const double x = p.x, y = p.y, z = p.z;
      const double range_sq = x * x + y * y + z * z;
      // NaN fails both comparisons, so missing points drop out here too.
      if (range_sq >= min_sq && range_sq <= max_sq) {
        row.x += x;
        row.y += y;
        row.z += z;
        row.count += 1.0;
        row2.xx += x * x;
        row2.xy += x * y;
        row2.xz += x * z;
        row2.yy += y * y;
        row2.yz += y * z;
        row2.zz += z * z;
      }
      first_[here + 1 + c] = first_[above + 1 + c] + row;
      second_[here + 1 + c] = second_[above + 1 + c] + row2;
    }
  }
}

size_t OrganizedNormalEstimator::validSamples() const {
  return first_.empty() ? 0 : static_cast<size_t>(first_.back().count);
}

template <typename Moments>
Moments OrganizedNormalEstimator::boxSum(const std::vector<Moments>& integral, int c0, int r0, int c1, int r1) const {
  c0 = std::clamp(c0, 0, grid_width_);
  c1 = std::clamp(c1, 0, grid_width_);
  r0 = std::clamp(r0, 0, grid_height_);
  r1 = std::clamp(r1, 0, grid_height_);
  const size_t stride = static_cast<size_t>(grid_width_) + 1;
  const Moments& a = integral[r0 * stride + c0];
  const Moments& b = integral[r0 * stride + c1];
  const Moments& c = integral[r1 * stride + c0];
  const Moments& d = integral[r1 * stride + c1];
  return d - b - c + a;
}

bool OrganizedNormalEstimator::normalAt(int u, int v, const Eigen::Vector3f& point, Eigen::Vector3f& normal) const {
  if (first_.empty()) return false;
  const int c = u / params_.sample_step;
  const int r = v / params_.sample_step;
  const int k = radius_;
  const FirstMoments left = boxSum(first_, c - k, r - k, c, r + k + 1);
  const FirstMoments right = boxSum(first_, c + 1, r - k, c + k + 1, r + k + 1);
  const FirstMoments top = boxSum(first_, c - k, r - k, c + k + 1, r);
  const FirstMoments bottom = boxSum(first_, c - k, r + 1, c + k + 1, r + k + 1);
  const double min_count = std::max(2.0, std::ceil(params_.min_half_fill * k * (2 * k + 1)));
  if (left.count < min_count || right.count < min_count || top.count < min_count || bottom.count < min_count)
    return false;
  auto mean = [](const FirstMoments& m) -> Eigen::Vector3d { return Eigen::Vector3d(m.x, m.y, m.z) / m.count; };
  const Eigen::Vector3d horizontal = mean(right) - mean(left);
  const Eigen::Vector3d vertical = mean(bottom) - mean(top);
  Eigen::Vector3d n = vertical.cross(horizontal);
  const double length = n.norm();
  if (!(length > 1e-12)) return false;
  n /= length;

  // Planarity: variance of the whole window along n, from its second moments.
  const FirstMoments all = boxSum(first_, c - k, r - k, c + k + 1, r + k + 1);
  const SecondMoments all2 = boxSum(second_, c - k, r - k, c + k + 1, r + k + 1);
  const double inv = 1.0 / all.count;
  const Eigen::Vector3d mu(all.x * inv, all.y * inv, all.z * inv);
  Eigen::Matrix3d second;
  second << all2.xx, all2.xy, all2.xz, all2.xy, all2.yy, all2.yz, all2.xz, all2.yz, all2.zz;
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
