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

/// camera_info's size and K (not checked: see cameraInfoProblem).
CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info);

/// "" or what makes a camera_info unusable, naming the field: a size outside [1, 16384], a
/// focal length (K[0] fx, K[4] fy) not finite and > 0, a principal point (K[2] cx, K[5] cy)
/// not finite or outside the image, or a non-finite entry of K, D, R or P (P's focal lengths
/// must be > 0 when P is set). Every reader of camera_info checks it first (issue 22: a NaN fx
/// got through to a throw that took the nodelet manager down).
std::string cameraInfoProblem(const sensor_msgs::CameraInfo& info);

/// Fills `cloud` and returns "" or, for an image that cannot be converted (encoding, size,
/// step, intrinsics), leaves it alone and says why.
std::string depthImageToCloudMsg(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                                 sensor_msgs::PointCloud2& cloud);

}  // namespace wheelchair_nav
