#include "wheelchair_nav/sensors/depth_decoding.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

namespace wheelchair_nav {

std::string decodeDepthImage(const uint8_t* data, size_t size, size_t step, int width, int height,
                             DepthPixelType type, DepthImage& out, double units_per_metre) {
  if (width < 0 || height < 0) return "negative image size";
  const bool integers = type == DepthPixelType::kUnsigned16;
  const size_t row_bytes = static_cast<size_t>(width) * (integers ? sizeof(uint16_t) : sizeof(float));
  if (step < row_bytes) return "step is less than width * pixel size";
  if (size < step * static_cast<size_t>(height)) return "data is shorter than step * height";
  if (integers && !(units_per_metre > 0.0)) return "units_per_metre must be > 0";
  DepthImage image;
  image.width = width;
  image.height = height;
  image.units_per_metre = units_per_metre;
  const size_t pixels = static_cast<size_t>(width) * height;
  uint8_t* rows;
  if (integers) {
    image.values.resize(pixels);
    rows = reinterpret_cast<uint8_t*>(image.values.data());
  } else {
    image.metres.resize(pixels);
    rows = reinterpret_cast<uint8_t*>(image.metres.data());
  }
  if (row_bytes > 0)  // memcpy: a row need not be aligned for its pixels
    for (int v = 0; v < height; ++v) std::memcpy(rows + v * row_bytes, data + v * step, row_bytes);
  out = std::move(image);
  return "";
}

DepthMetres::DepthMetres(const DepthImage& image) : size_(static_cast<size_t>(image.width) * image.height) {
  if (image.width < 0 || image.height < 0) throw std::invalid_argument("DepthImage: negative size");
  if (image.metres.empty() && image.values.size() == size_) {
    if (!(image.units_per_metre > 0.0)) throw std::invalid_argument("DepthImage: units_per_metre must be > 0");
    integers_ = image.values.data();
    metres_per_unit_ = static_cast<float>(1.0 / image.units_per_metre);
  } else if (image.values.empty() && image.metres.size() == size_) {
    floats_ = image.metres.data();
  } else {
    throw std::invalid_argument("DepthImage " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " holds " + std::to_string(image.values.size()) + " 16-bit and " +
                                std::to_string(image.metres.size()) + " float pixels: one of the two must hold them all");
  }
}

pcl::PointCloud<pcl::PointXYZ>::Ptr depthImageToCloud(const DepthImage& depth, const CameraIntrinsics& k) {
  if (depth.width != k.width || depth.height != k.height)
    throw std::invalid_argument("depthImageToCloud: image is " + std::to_string(depth.width) + "x" +
                                std::to_string(depth.height) + ", intrinsics are for " + std::to_string(k.width) + "x" +
                                std::to_string(k.height));
  const DepthMetres metres(depth);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->width = static_cast<uint32_t>(k.width);
  cloud->height = static_cast<uint32_t>(k.height);
  cloud->is_dense = false;
  cloud->points.resize(metres.size());
  const float inverse_fx = static_cast<float>(1.0 / k.fx), inverse_fy = static_cast<float>(1.0 / k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  for (int v = 0; v < k.height; ++v) {
    const float ray_y = (static_cast<float>(v) - cy) * inverse_fy;
    for (int u = 0; u < k.width; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      pcl::PointXYZ& p = cloud->points[i];
      const float z = metres[i];
      if (std::isnan(z)) {
        p.x = p.y = p.z = z;
        continue;
      }
      p.x = z * (static_cast<float>(u) - cx) * inverse_fx;
      p.y = z * ray_y;
      p.z = z;
    }
  }
  return cloud;
}

}  // namespace wheelchair_nav
