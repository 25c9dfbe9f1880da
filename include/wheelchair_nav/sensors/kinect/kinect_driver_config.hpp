#pragma once
// The Kinect v1 driver's settings and parameter names (its nodelet's private parameters,
// launch/kinect.launch), read by readKinectDriverConfig for any `Params` as readIcpConfig().
#include <string>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/common/param_checks.hpp"
#include "wheelchair_nav/sensors/camera_calibration_yaml.hpp"
#include "wheelchair_nav/sensors/kinect_depth.hpp"
#include "wheelchair_nav/sensors/kinect_stream_watchdog.hpp"

namespace wheelchair_nav {

struct KinectDriverConfig {
  std::string camera = "odom_camera";
  int device_index = 0;
  KinectDepthFormat depth_format = KinectDepthFormat::kMillimetres;
  DepthImageEncoding encoding = DepthImageEncoding::kMillimetres16UC1;
  std::string frame_id;    ///< default <camera>_depth_optical_frame
  std::string link_frame;  ///< default <camera>_link; with publish_optical_tf
  bool publish_optical_tf = true;
  CameraCalibration calibration;  ///< the factory intrinsics, or camera_info_url's file
  std::string calibration_source = "factory Kinect v1 depth intrinsics";
  KinectDisparityModel disparity;
  KinectWatchdogConfig watchdog;
};

/// `under_fakenect`: the replay library is loaded (FAKENECT_PATH set), which has 11-bit depth only.
template <typename Params>
KinectDriverConfig readKinectDriverConfig(const Params& p, bool under_fakenect) {
  KinectDriverConfig c;
  c.camera = p.nonEmpty("camera", c.camera);
  c.device_index = p.get("device_index", c.device_index);
  if (c.device_index < 0) p.fail("device_index", "must be >= 0, got " + std::to_string(c.device_index));
  try {
    c.depth_format = parseKinectDepthFormat(p.template get<std::string>("depth_format", "mm"));
  } catch (const std::invalid_argument& e) {
    p.fail("depth_format", e.what());
  }
  // Debian 12's fakenect (libfreenect 0.5.3) aborts the process when asked for any depth
  // mode but 11-bit.
  if (c.depth_format == KinectDepthFormat::kMillimetres && under_fakenect)
    p.fail("depth_format", "must be '11bit' under fakenect (FAKENECT_PATH is set): its replay has no 'mm' mode");
  try {
    c.encoding = parseDepthImageEncoding(p.template get<std::string>("encoding", "16UC1"));
  } catch (const std::invalid_argument& e) {
    p.fail("encoding", e.what());
  }
  c.frame_id = p.nonEmpty("frame_id", c.camera + "_depth_optical_frame");
  c.publish_optical_tf = p.get("publish_optical_tf", c.publish_optical_tf);
  c.link_frame = p.nonEmpty("link_frame", c.camera + "_link");
  if (c.publish_optical_tf) p.requireUniqueFrames({{"link_frame", c.link_frame}, {"frame_id", c.frame_id}});
  const std::string chair_file = p.template get<std::string>("chair_file", "");
  if (!chair_file.empty()) {
    ChairProfile chair;
    try {
      chair = loadChairProfile(chair_file);
    } catch (const std::exception& e) {
      p.fail("chair_file", e.what());
    }
    // The chair profile names the cameras whose mounts (<camera>_link) it publishes.
    if (!chair.camera(c.camera))
      p.fail("camera", "'" + c.camera + "' is not one of the cameras of the chair profile " + chair_file);
  }
  c.calibration.intrinsics = kinectV1DepthIntrinsics();
  std::string url = p.template get<std::string>("camera_info_url", "");
  if (url.rfind("file://", 0) == 0) url = url.substr(7);
  if (!url.empty()) {
    try {
      c.calibration = loadCameraCalibrationYaml(url);
    } catch (const std::exception& e) {
      p.fail("camera_info_url", e.what());
    }
    const CameraIntrinsics factory = kinectV1DepthIntrinsics();
    if (c.calibration.intrinsics.width != factory.width || c.calibration.intrinsics.height != factory.height)
      p.fail("camera_info_url", "is a " + std::to_string(c.calibration.intrinsics.width) + " x " +
                                    std::to_string(c.calibration.intrinsics.height) +
                                    " calibration; the depth stream is 640 x 480");
    c.calibration_source = url;
  }
  c.disparity.inverse_depth_scale = p.get("inverse_depth_scale", c.disparity.inverse_depth_scale);
  c.disparity.inverse_depth_offset = p.get("inverse_depth_offset", c.disparity.inverse_depth_offset);
  p.failOnProblem(c.disparity.validate());
  c.watchdog.expected_rate = p.positive("expected_rate", c.watchdog.expected_rate);
  c.watchdog.frame_timeout = p.positive("frame_timeout", c.watchdog.frame_timeout);
  c.watchdog.reconnect_interval = p.positive("reconnect_interval", c.watchdog.reconnect_interval);
  p.failOnProblem(c.watchdog.validate());
  return c;
}

}  // namespace wheelchair_nav
