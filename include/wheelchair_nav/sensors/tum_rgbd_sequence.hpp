#pragma once
// Depth sequences in the layout of the TUM RGB-D benchmark (Sturm et al. 2012):
//   DIR/depth.txt        "timestamp depth/<stamp>.png" per line, '#' comments
//   DIR/depth/*.png      16-bit, 5000 units per metre, 0 = no return
//   DIR/groundtruth.txt  "timestamp tx ty tz qx qy qz qw": the camera's optical frame in the world
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "wheelchair_nav/sensors/depth_image.hpp"

namespace wheelchair_nav {

/// Scale of the benchmark's depth PNGs.
constexpr double kTumDepthUnitsPerMetre = 5000.0;

struct TumRgbdFrame {
  double stamp = 0.0;
  std::string depth_path;  ///< absolute (directory joined with depth.txt's entry)
  bool has_ground_truth = false;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  ///< interpolated at `stamp`
};

class TumRgbdSequence {
 public:
  /// Reads depth.txt and, when present, groundtruth.txt; each depth frame gets the ground
  /// truth interpolated at its stamp (translation linearly, rotation by slerp) between the
  /// two poses around it, if both exist and are at most max_ground_truth_gap seconds apart.
  /// Throws std::runtime_error naming the file and line of anything malformed.
  explicit TumRgbdSequence(const std::string& directory, double max_ground_truth_gap = 0.1);

  const std::string& directory() const { return directory_; }
  size_t size() const { return frames_.size(); }
  const TumRgbdFrame& frame(size_t i) const { return frames_.at(i); }
  const std::vector<TumRgbdFrame>& frames() const { return frames_; }

  /// The depth PNG of frame i (values, units_per_metre = 5000), decoded by decodeDepthImage.
  /// Throws std::runtime_error if the file is missing or not a single-channel 16-bit image.
  DepthImage loadDepth(size_t i) const;

 private:
  std::string directory_;
  std::vector<TumRgbdFrame> frames_;
};

}  // namespace wheelchair_nav
