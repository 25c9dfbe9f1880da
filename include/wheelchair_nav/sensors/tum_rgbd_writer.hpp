#pragma once
// Writes a depth sequence in the TUM RGB-D benchmark layout (see tum_rgbd_sequence.hpp),
// e.g. from the simulator, so that the same tools read simulated and real recordings.
#include <Eigen/Geometry>
#include <fstream>
#include <string>

#include "wheelchair_nav/sensors/depth_image.hpp"

namespace wheelchair_nav {

class TumRgbdWriter {
 public:
  /// Creates DIR and DIR/depth and starts depth.txt and groundtruth.txt (truncating them).
  /// Throws std::runtime_error when it cannot.
  explicit TumRgbdWriter(const std::string& directory);

  /// Writes depth/<stamp>.png rescaled to 5000 units per metre (values that do not fit in
  /// 16 bits become 0, "no return") and one line in each list. Stamps must increase.
  /// Throws std::runtime_error on I/O failure, std::invalid_argument on a bad image or stamp.
  void addFrame(double stamp, const DepthImage& depth, const Eigen::Isometry3d& T_world_camera);

  size_t frames() const { return frames_; }

 private:
  std::string directory_;
  std::ofstream depth_list_;
  std::ofstream ground_truth_;
  size_t frames_ = 0;
  double last_stamp_ = 0.0;
};

}  // namespace wheelchair_nav
