#pragma once
// Reads a recorded run (encoders, depth images, camera info, tf_static, ground truth) from a
// bag into the core's RecordedRun, for the offline tools.
#include <string>

#include "wheelchair_nav/core/recorded_run.hpp"

namespace wheelchair_nav {

struct BagRunTopics {
  std::string encoders = "wheel_encoders";
  std::string depth = "odom_camera/depth/image_raw";
  std::string camera_info = "odom_camera/depth/camera_info";
  std::string truth = "ground_truth";
  std::string base_frame = "base_link";
};

/// Topics match with or without a leading '/'. Throws std::runtime_error naming what is
/// missing (no encoders, no depth, no camera_info, no extrinsic base_frame -> depth frame in
/// /tf_static or /tf) or unreadable (an unsupported depth encoding).
RecordedRun readBagRun(const std::string& path, const BagRunTopics& topics = {});

}  // namespace wheelchair_nav
