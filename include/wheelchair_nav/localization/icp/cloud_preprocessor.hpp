#pragma once
// Kinect cloud -> registration input: drop non-finite points, crop the range, downsample
// (organised stride or voxel grid), estimate normals.
#include <cstddef>
#include <memory>
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "wheelchair_nav/localization/icp/icp_config.hpp"

namespace wheelchair_nav {

class OrganizedNormalEstimator;

struct PreprocessedCloud {
  /// Organised (a pixel grid, missing points all-NaN) or a plain list of finite points.
  /// Normals are NaN where none was estimated (or none asked for).
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud;
  bool organized = false;
  CameraIntrinsics intrinsics;   ///< of cloud's grid when organized (input intrinsics / stride)
  size_t input_points = 0;       ///< points in the input, finite or not
  /// Finite and within the range limits; organised clouds: among the pixels read (every
  /// max(1, stride / 2)-th with normals, else the grid's).
  size_t finite_points = 0;
  size_t valid_points = 0;       ///< finite points in `cloud`
  size_t normal_points = 0;      ///< of those, with a normal
  std::string failure;           ///< why `cloud` is unusable; empty when it is fine
};

class CloudPreprocessor {
 public:
  /// Throws std::invalid_argument when config.validate() fails.
  explicit CloudPreprocessor(const PreprocessConfig& config);
  ~CloudPreprocessor();
  CloudPreprocessor(const CloudPreprocessor&) = delete;
  CloudPreprocessor& operator=(const CloudPreprocessor&) = delete;

  /// Never throws for bad data: an empty, all-NaN or wrongly sized cloud gives a result with
  /// `failure` set. Organised striding (and kNone on an organised cloud) needs the cloud to
  /// be intrinsics.width x intrinsics.height; other inputs are processed as point lists.
  PreprocessedCloud process(const pcl::PointCloud<pcl::PointXYZ>& cloud);

  const PreprocessConfig& config() const { return config_; }

 private:
  PreprocessedCloud processOrganized(const pcl::PointCloud<pcl::PointXYZ>& cloud, int stride);
  PreprocessedCloud processUnorganized(const pcl::PointCloud<pcl::PointXYZ>& cloud);

  PreprocessConfig config_;
  std::unique_ptr<OrganizedNormalEstimator> normal_estimator_;
};

}  // namespace wheelchair_nav
