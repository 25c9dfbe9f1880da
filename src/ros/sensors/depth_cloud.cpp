#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

#include <sensor_msgs/PointField.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace wheelchair_nav {

std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud) {
  namespace enc = sensor_msgs::image_encodings;
  const bool millimetres = image.encoding == enc::TYPE_16UC1 || image.encoding == enc::MONO16;
  const bool metres = image.encoding == enc::TYPE_32FC1;
  if (!millimetres && !metres) return "encoding '" + image.encoding + "' is not 16UC1, mono16 or 32FC1";
  if (image.is_bigendian) return "big-endian image";
  const size_t pixel = millimetres ? 2 : 4;
  if (image.step < static_cast<uint64_t>(image.width) * pixel) return "step is less than width * pixel size";
  if (image.data.size() < static_cast<uint64_t>(image.step) * image.height) return "data is shorter than step * height";
  if (info.width != image.width || info.height != image.height)
    return "camera_info is for " + std::to_string(info.width) + "x" + std::to_string(info.height) + ", the image is " +
           std::to_string(image.width) + "x" + std::to_string(image.height);
  const double fx = info.K[0], fy = info.K[4], cx = info.K[2], cy = info.K[5];
  if (!(fx > 0.0 && fy > 0.0 && std::isfinite(cx) && std::isfinite(cy))) return "camera_info has no valid K";

  cloud.header = image.header;
  cloud.width = image.width;
  cloud.height = image.height;
  cloud.is_bigendian = false;
  cloud.is_dense = false;
  cloud.point_step = 16;  // x, y, z and padding, as depth_image_proc's
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.fields.resize(3);
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    cloud.fields[i].name = names[i];
    cloud.fields[i].offset = static_cast<uint32_t>(4 * i);
    cloud.fields[i].datatype = sensor_msgs::PointField::FLOAT32;
    cloud.fields[i].count = 1;
  }
  cloud.data.assign(static_cast<size_t>(cloud.row_step) * cloud.height, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inverse_fx = static_cast<float>(1.0 / fx), inverse_fy = static_cast<float>(1.0 / fy);
  for (uint32_t v = 0; v < image.height; ++v) {
    const uint8_t* row = image.data.data() + static_cast<size_t>(v) * image.step;
    const float ray_y = (static_cast<float>(v) - static_cast<float>(cy)) * inverse_fy;
    for (uint32_t u = 0; u < image.width; ++u) {
      float z;
      if (millimetres) {
        uint16_t mm;
        std::memcpy(&mm, row + u * 2, 2);
        z = mm == 0 ? nan : 0.001f * mm;
      } else {
        std::memcpy(&z, row + u * 4, 4);
        if (!(std::isfinite(z) && z > 0.0f)) z = nan;
      }
      const float xyz[3] = {z * (static_cast<float>(u) - static_cast<float>(cx)) * inverse_fx, z * ray_y, z};
      std::memcpy(cloud.data.data() + static_cast<size_t>(v) * cloud.row_step + u * cloud.point_step, xyz, sizeof xyz);
    }
  }
  return "";
}

}  // namespace wheelchair_nav
