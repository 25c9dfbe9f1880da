#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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

namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// "" or "<name>[i] is nan" for the first non-finite entry.
template <typename Values>
std::string firstNonFinite(const char* name, const Values& values) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) return std::string(name) + "[" + std::to_string(i) + "] is " + number(values[i]);
  return "";
}

}  // namespace

std::string cameraInfoProblem(const sensor_msgs::CameraInfo& info) {
  constexpr uint32_t kMaxSide = 16384;
  if (info.width < 1 || info.height < 1 || info.width > kMaxSide || info.height > kMaxSide)
    return "image size " + std::to_string(info.width) + "x" + std::to_string(info.height) + " is outside [1, " +
           std::to_string(kMaxSide) + "] pixels";
  const auto& K = info.K;
  const auto focal = [](const char* name, double f) {
    return std::isfinite(f) && f > 0.0 ? std::string() : std::string(name) + " is " + number(f) + " (focal lengths must be finite and > 0)";
  };
  if (std::string why = focal("fx (K[0])", K[0]); !why.empty()) return why;
  if (std::string why = focal("fy (K[4])", K[4]); !why.empty()) return why;
  const auto centre = [](const char* name, double c, uint32_t side) {
    return std::isfinite(c) && c >= 0.0 && c <= side
               ? std::string()
               : std::string(name) + " is " + number(c) + " (the principal point must lie in the image, [0, " +
                     std::to_string(side) + "])";
  };
  if (std::string why = centre("cx (K[2])", K[2], info.width); !why.empty()) return why;
  if (std::string why = centre("cy (K[5])", K[5], info.height); !why.empty()) return why;
  if (std::string why = firstNonFinite("K", K); !why.empty()) return why;
  if (std::string why = firstNonFinite("D", info.D); !why.empty()) return why;
  if (std::string why = firstNonFinite("R", info.R); !why.empty()) return why;
  if (std::string why = firstNonFinite("P", info.P); !why.empty()) return why;
  const bool has_projection = std::any_of(info.P.begin(), info.P.end(), [](double v) { return v != 0.0; });
  if (has_projection && !(info.P[0] > 0.0 && info.P[5] > 0.0))
    return "P's focal lengths (P[0], P[5]) are " + number(info.P[0]) + ", " + number(info.P[5]) + " (must be > 0)";
  return "";
}

std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud) {
  DepthImage depth;
  if (const std::string problem = depthImageFromMsg(image, depth); !problem.empty()) return problem;
  if (info.width != image.width || info.height != image.height)
    return "camera_info is for " + std::to_string(info.width) + "x" + std::to_string(info.height) + ", the image is " +
           std::to_string(image.width) + "x" + std::to_string(image.height);
  // An empty image needs no intrinsics (its cloud is empty); any other, valid ones.
  if (const std::string problem = image.width * image.height == 0 ? "" : cameraInfoProblem(info); !problem.empty())
    return "camera_info refused: " + problem;
  const CameraIntrinsics k = intrinsicsFromCameraInfo(info);
  // x, y, z and padding (point_step 16), as depth_image_proc's.
  pcl::toROSMsg(*depthImageToCloud(depth, k), cloud);
  cloud.header = image.header;
  return "";
}

}  // namespace wheelchair_nav
