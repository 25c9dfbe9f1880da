#pragma once
// The finite points of a PointCloud2 (x, y, z float fields), thinned and moved into another
// frame: what the obstacle mapper and the controller's obstacle stop take from a Kinect cloud.
#include <Eigen/Geometry>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace wheelchair_nav {

/// Organised clouds: every stride-th pixel of every stride-th row; unorganised: every point.
/// Reads each field at its own offset and each row at row_step. `msg` must pass
/// cloudProblem() (cloud_validation.hpp); stride < 1 counts as 1.
inline std::vector<Eigen::Vector3f> stridedFinitePoints(const sensor_msgs::PointCloud2& msg, int stride,
                                                        const Eigen::Isometry3f& T) {
  const uint32_t step = static_cast<uint32_t>(std::max(stride, 1));
  uint32_t offset[3] = {0, 0, 0};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    for (const auto& f : msg.fields)
      if (f.name == names[i]) offset[i] = f.offset;
  const bool organised = msg.height > 1;
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(msg.width) * msg.height / (organised ? step * step : 1) + 1);
  for (uint32_t v = 0; v < msg.height; v += organised ? step : 1) {
    const uint8_t* row = msg.data.data() + static_cast<size_t>(v) * msg.row_step;
    for (uint32_t u = 0; u < msg.width; u += organised ? step : 1) {
      const uint8_t* point = row + static_cast<size_t>(u) * msg.point_step;
      float xyz[3];
      for (int i = 0; i < 3; ++i) std::memcpy(&xyz[i], point + offset[i], sizeof(float));
      const Eigen::Vector3f p(xyz[0], xyz[1], xyz[2]);
      if (p.allFinite()) points.push_back(T * p);
    }
  }
  return points;
}

}  // namespace wheelchair_nav
