#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <limits>

#include "wheelchair_nav/sensors/depth_decoding.hpp"

namespace wheelchair_nav {

std::string depthImageFromMsg(const sensor_msgs::Image& image, DepthImage& depth) {
  namespace enc = sensor_msgs::image_encodings;
  DepthPixelType type;
  if (image.encoding == enc::TYPE_16UC1 || image.encoding == enc::MONO16) type = DepthPixelType::kUnsigned16;
  else if (image.encoding == enc::TYPE_32FC1) type = DepthPixelType::kFloat32Metres;
  else return "encoding '" + image.encoding + "' is not 16UC1, mono16 or 32FC1";
  if (image.is_bigendian) return "big-endian image";
  constexpr uint32_t kMaxSide = std::numeric_limits<int>::max();
  if (image.width > kMaxSide || image.height > kMaxSide) return "image size beyond int";
  return decodeDepthImage(image.data.data(), image.data.size(), image.step, static_cast<int>(image.width),
                          static_cast<int>(image.height), type, depth);  // REP-118's millimetres: 1000 per metre
}

CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  CameraIntrinsics k;
  k.width = static_cast<int>(info.width);
  k.height = static_cast<int>(info.height);
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  return k;
}

std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud) {
  DepthImage depth;
  if (const std::string problem = depthImageFromMsg(image, depth); !problem.empty()) return problem;
  if (info.width != image.width || info.height != image.height)
    return "camera_info is for " + std::to_string(info.width) + "x" + std::to_string(info.height) + ", the image is " +
           std::to_string(image.width) + "x" + std::to_string(image.height);
  const CameraIntrinsics k = intrinsicsFromCameraInfo(info);
  if (!(k.fx > 0.0 && k.fy > 0.0 && std::isfinite(k.cx) && std::isfinite(k.cy))) return "camera_info has no valid K";
  // x, y, z and padding (point_step 16), as depth_image_proc's.
  pcl::toROSMsg(*depthImageToCloud(depth, k), cloud);
  cloud.header = image.header;
  return "";
}

}  // namespace wheelchair_nav
