#pragma once
// A camera that keeps sending its last frame would register as "no motion" with full
// confidence, and the EKF would believe it (bench faults: 2.7 m off after 5 s frozen). Real
// depth frames always differ by their noise: a frame identical to the previous one is refused.
// The ICP odometry nodelet and the offline odometry ask the same gate.
#include <cstddef>
#include <cstdint>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "wheelchair_nav/sensors/depth_image.hpp"

namespace wheelchair_nav {

class FrozenFrameGate {
 public:
  /// Whether this frame repeats the previous one it was given: `bytes` the frame as the camera
  /// sent it (compared by frameFingerprint), `points` its cloud. Frames with no return at all
  /// are alike too: they are not frozen (they go on to fail as empty). Every frame counts as
  /// the previous for the next one, refused or not.
  bool repeatsPrevious(const void* bytes, size_t size, const pcl::PointCloud<pcl::PointXYZ>& points);
  /// The same for a decoded image (its pixels are the bytes).
  bool repeatsPrevious(const DepthImage& image, const pcl::PointCloud<pcl::PointXYZ>& points);

 private:
  uint64_t last_fingerprint_ = 0;
  bool have_fingerprint_ = false;
};

}  // namespace wheelchair_nav
