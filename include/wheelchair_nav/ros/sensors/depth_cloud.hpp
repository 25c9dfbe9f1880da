#pragma once
// sensor_msgs depth images and camera_info into the core's DepthImage and CameraIntrinsics
// (the decoding itself is sensors/depth_decoding.hpp, shared with the offline tools), and a
// depth image into an organised PointCloud2 of x, y, z float32 in the image's frame (pinhole,
// camera_info's K), NaN where the camera had no return: what depth_image_proc's point_cloud_xyz
// makes, without image_transport (whose plugin loading races when two such nodelets start in
// one manager).
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"
#include "wheelchair_nav/sensors/depth_image.hpp"

namespace wheelchair_nav {

/// 16UC1 / mono16 (millimetres) or 32FC1 (metres, kept as they are) into `depth`; returns ""
/// or, leaving `depth` alone, why the image cannot be read (encoding, byte order, step, size).
std::string depthImageFromMsg(const sensor_msgs::Image& image, DepthImage& depth);

/// camera_info's size and K (not checked).
CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info);

/// Fills `cloud` and returns "" or, for an image that cannot be converted (encoding, size,
/// step, intrinsics), leaves it alone and says why.
std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud);

}  // namespace wheelchair_nav
