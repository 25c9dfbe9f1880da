#pragma once
// Depth decoding, once for every input: the nodelets' and the bag reader's sensor_msgs/Image
// (through ros/sensors/depth_cloud.hpp) and the TUM RGB-D reader's PNGs become a DepthImage
// here, and a DepthImage becomes metres and points here. REP-118: 16UC1 in millimetres with
// 0 = no return, 32FC1 in metres with NaN = no return (+-Inf, 0 and negative depths, which
// some drivers send, count as no return too).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"
#include "wheelchair_nav/sensors/depth_image.hpp"

namespace wheelchair_nav {

/// How the pixels of raw depth rows are stored.
enum class DepthPixelType {
  kUnsigned16,     ///< 16UC1, mono16, a 16-bit PNG: integers of 1 / units_per_metre m
  kFloat32Metres,  ///< 32FC1
};

/// Rows of `width` little-endian pixels, `step` bytes apart (sensor_msgs/Image's layout, a
/// cv::Mat's), `size` bytes in all, into `out` as they are (kUnsigned16 into `values` with
/// `units_per_metre`, kFloat32Metres into `metres`). Returns "" or, leaving `out` alone, why
/// the bytes do not hold such an image.
std::string decodeDepthImage(const uint8_t* data, size_t size, size_t step, int width, int height,
                             DepthPixelType type, DepthImage& out, double units_per_metre = 1000.0);

/// A DepthImage's pixels in metres, NaN where the camera had no return.
class DepthMetres {
 public:
  /// Throws std::invalid_argument unless exactly one of values and metres holds width * height
  /// pixels (and, for values, units_per_metre > 0). Keeps a view: `image` must outlive it.
  explicit DepthMetres(const DepthImage& image);

  float operator[](size_t i) const {
    if (floats_) {
      const float z = floats_[i];
      return std::isfinite(z) && z > 0.0f ? z : kNoReturn;
    }
    return integers_[i] == 0 ? kNoReturn : integers_[i] * metres_per_unit_;
  }
  size_t size() const { return size_; }

 private:
  static constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();
  const uint16_t* integers_ = nullptr;
  const float* floats_ = nullptr;
  float metres_per_unit_ = 0.0f;
  size_t size_ = 0;
};

/// Organised cloud (optical frame) of a depth image: pixel (u, v) with depth z becomes
/// (z (u - cx) / fx, z (v - cy) / fy, z), missing pixels NaN (what depth_image_proc's
/// point_cloud_xyz makes). The intrinsics' width and height must match the image, and the
/// image be consistent (std::invalid_argument otherwise).
pcl::PointCloud<pcl::PointXYZ>::Ptr depthImageToCloud(const DepthImage& depth, const CameraIntrinsics& intrinsics);

}  // namespace wheelchair_nav
