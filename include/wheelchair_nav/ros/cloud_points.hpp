#pragma once
// The finite points of a PointCloud2 (x, y, z float fields), thinned and moved into another
// frame: what the obstacle mapper and the controller's obstacle stop take from a Kinect cloud.
#include <Eigen/Geometry>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <vector>

namespace wheelchair_nav {

/// Organised clouds: every stride-th pixel of every stride-th row; unorganised: every point.
inline std::vector<Eigen::Vector3f> stridedFinitePoints(const sensor_msgs::PointCloud2& msg, int stride,
                                                        const Eigen::Isometry3f& T) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(msg.width) * msg.height / static_cast<size_t>(stride * stride) + 1);
  sensor_msgs::PointCloud2ConstIterator<float> it(msg, "x");
  for (uint32_t v = 0; v < msg.height; ++v) {
    for (uint32_t u = 0; u < msg.width; ++u, ++it) {
      if (msg.height > 1 && (u % stride != 0 || v % stride != 0)) continue;
      const Eigen::Vector3f p(it[0], it[1], it[2]);
      if (p.allFinite()) points.push_back(T * p);
    }
  }
  return points;
}

}  // namespace wheelchair_nav
