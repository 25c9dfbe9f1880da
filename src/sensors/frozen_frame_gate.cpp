#include "wheelchair_nav/sensors/frozen_frame_gate.hpp"

#include <algorithm>
#include <cmath>

#include "wheelchair_nav/sensors/frame_fingerprint.hpp"

namespace wheelchair_nav {

bool FrozenFrameGate::repeatsPrevious(const void* bytes, size_t size, const pcl::PointCloud<pcl::PointXYZ>& points) {
  const uint64_t fingerprint = frameFingerprint(bytes, size);
  const bool frozen = have_fingerprint_ && fingerprint == last_fingerprint_ &&
                      std::any_of(points.begin(), points.end(), [](const pcl::PointXYZ& p) { return std::isfinite(p.z); });
  last_fingerprint_ = fingerprint;
  have_fingerprint_ = true;
  return frozen;
}

bool FrozenFrameGate::repeatsPrevious(const DepthImage& image, const pcl::PointCloud<pcl::PointXYZ>& points) {
  if (!image.metres.empty()) return repeatsPrevious(image.metres.data(), image.metres.size() * sizeof(float), points);
  return repeatsPrevious(image.values.data(), image.values.size() * sizeof(uint16_t), points);
}

}  // namespace wheelchair_nav
