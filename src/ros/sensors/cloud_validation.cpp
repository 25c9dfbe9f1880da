#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointField.h>

#include <limits>

namespace wheelchair_nav {

std::string cloudProblem(const sensor_msgs::PointCloud2& msg) {
  if (msg.is_bigendian) return "big-endian data";
  if (msg.point_step == 0) return "point_step is 0";
  for (const char* name : {"x", "y", "z"}) {
    const sensor_msgs::PointField* field = nullptr;
    for (const auto& f : msg.fields) {
      if (f.name != name) continue;
      if (field) return std::string("two '") + name + "' fields";
      field = &f;
    }
    if (!field) return std::string("no '") + name + "' field";
    if (field->datatype != sensor_msgs::PointField::FLOAT32) return std::string("field '") + name + "' is not float32";
    if (field->count < 1) return std::string("field '") + name + "' has count 0";
    if (static_cast<uint64_t>(field->offset) + 4 > msg.point_step)
      return std::string("field '") + name + "' lies past point_step";
  }
  const uint64_t row = static_cast<uint64_t>(msg.width) * msg.point_step;
  if (msg.row_step < row) return "row_step is less than width * point_step";
  const uint64_t needed = static_cast<uint64_t>(msg.row_step) * msg.height;
  if (needed > std::numeric_limits<uint32_t>::max()) return "size overflows";
  if (msg.data.size() < needed) return "data is shorter than row_step * height";
  return "";
}

void cloudFromMsg(const sensor_msgs::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>& out) {
  if (static_cast<size_t>(msg.width) * msg.height == 0) {
    out.clear();
    pcl_conversions::toPCL(msg.header, out.header);
    return;
  }
  pcl::fromROSMsg(msg, out);
}

}  // namespace wheelchair_nav
