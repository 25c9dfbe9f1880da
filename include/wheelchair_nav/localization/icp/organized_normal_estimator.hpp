#pragma once
// Surface normals of an organised depth cloud in O(1) per pixel, from integral images.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace wheelchair_nav {

/// Integral images of the points (sums of x, y, z, their products, and counts) over the
/// input sampled every `sample_step` pixels. A normal at a pixel is the cross product of the
/// mean vertical and horizontal 3-D gradients over a square window (the difference of the
/// means of its bottom and top, right and left halves), as PCL's AVERAGE_3D_GRADIENT; it
/// faces the camera. The window's points must fit that plane: their RMS distance to it
/// (from the window's covariance) must stay below max_plane_rms(z), so windows across depth
/// edges, shadow holes or corners give no normal. Kinect noise grows as z^2, and so does
/// the tolerance: max_plane_rms(z) = plane_rms_floor + plane_rms_per_m2 * z^2.
class OrganizedNormalEstimator {
 public:
  struct Params {
    int window_radius_px = 6;       ///< half side of the window, input pixels
    int sample_step = 2;            ///< integral images sample every n-th pixel and row
    double plane_rms_floor = 0.003;   ///< m
    double plane_rms_per_m2 = 0.006;  ///< m per m^2 of depth
    double min_half_fill = 0.3;     ///< each half window must have this fraction of valid samples
  };

  explicit OrganizedNormalEstimator(Params params);

  /// Builds the integral images. Points that are not finite or whose distance from the
  /// optical centre is outside [min_range, max_range] count as missing.
  void setInput(const pcl::PointCloud<pcl::PointXYZ>& cloud, double min_range, double max_range);

  /// Unit normal at input pixel (u, v), facing the optical centre from `point`; false when
  /// the window is too empty or not planar (normal left unchanged).
  bool normalAt(int u, int v, const Eigen::Vector3f& point, Eigen::Vector3f& normal) const;

 /// Valid samples seen by the last setInput().
  size_t validSamples() const;

 private:
  /// Running sums up to (exclusive) a sample, one entry per corner of the sample grid; the
  /// first and second moments apart, since gradients need only the first. Added and
  /// subtracted member by member.
  struct FirstMoments {
    double x, y, z, count;
    FirstMoments operator+(const FirstMoments& o) const { return {x + o.x, y + o.y, z + o.z, count + o.count}; }
    FirstMoments operator-(const FirstMoments& o) const { return {x - o.x, y - o.y, z - o.z, count - o.count}; }
  };
  struct SecondMoments {
    double xx, xy, xz, yy, yz, zz;
    SecondMoments operator+(const SecondMoments& o) const {
      return {xx + o.xx, xy + o.xy, xz + o.xz, yy + o.yy, yz + o.yz, zz + o.zz};
    }
    SecondMoments operator-(const SecondMoments& o) const {
      return {xx - o.xx, xy - o.xy, xz - o.xz, yy - o.yy, yz - o.yz, zz - o.zz};
    }
  };
  /// Sums of `integral` (first_ or second_) over samples [c0, c1) x [r0, r1) (clamped to the grid).
  template <typename Moments>
  Moments boxSum(const std::vector<Moments>& integral, int c0, int r0, int c1, int r1) const;

  Params params_;
  int grid_width_ = 0;   // samples per row
  int grid_height_ = 0;  // sample rows
  int radius_ = 1;       // window half side in samples
  std::vector<FirstMoments> first_;    // (grid_height_ + 1) x (grid_width_ + 1)
  std::vector<SecondMoments> second_;  // same layout
};

}  // namespace wheelchair_nav
