#pragma once
// A PointCloud2 from the wire is checked before anything reads it: PCL's fromROSMsg and the
// point iterators trust the header's sizes and would read past the data of a malformed one.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

namespace wheelchair_nav {

/// Why `msg` cannot be read as x, y, z float32 points ("" when it can): a missing, doubled or
/// non-float32 x, y or z field, a field past point_step, row_step < width * point_step, data
/// shorter than row_step * height, big-endian data, or a size overflow.
std::string cloudProblem(const sensor_msgs::PointCloud2& msg);

/// pcl::fromROSMsg for a cloud cloudProblem() accepted. An empty one (0 points) comes out empty:
/// PCL 1.13's conversion takes the address of element 0 even then (UBSan: reference binding
/// to null pointer).
void cloudFromMsg(const sensor_msgs::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>& out);

}  // namespace wheelchair_nav
