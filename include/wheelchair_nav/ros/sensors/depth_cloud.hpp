#pragma once
// A depth image (16UC1 / mono16 in millimetres, or 32FC1 in metres) into an organised
// PointCloud2 of x, y, z float32 in the image's frame (pinhole, camera_info's K), NaN where the
// camera had no return: what depth_image_proc's point_cloud_xyz makes, without image_transport
// (whose plugin loading races when two such nodelets start in one manager).
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

namespace wheelchair_nav {

/// Fills `cloud` and returns "" or, for an image that cannot be converted (encoding, size,
/// step, intrinsics), leaves it alone and says why.
std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud);

}  // namespace wheelchair_nav
