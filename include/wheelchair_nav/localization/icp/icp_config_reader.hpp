#pragma once
// The ICP odometry's parameter names, shared by the nodelet (ROS parameters) and the offline
// tools (the same YAML file read directly), so a file tuned offline loads unchanged online.
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/localization/icp/icp_config.hpp"

namespace wheelchair_nav {

/// `Params` provides get<T>(name, fallback), fail(name, why) and require(problem) (both throw)
/// and ParamChecks' checked reads, as ParamReader and YamlParamReader do. Fails on the first invalid parameter.
template <typename Params>
IcpConfig readIcpConfig(const Params& p) {
  IcpConfig k;
  const std::string method = p.template get<std::string>("method", toString(k.method));
  if (!parseIcpMethod(method, k.method)) p.fail("method", "unknown method '" + method + "'");
  PreprocessConfig& pre = k.preprocess;
  pre.min_range_m = p.get("min_range", pre.min_range_m);
  pre.max_range_m = p.get("max_range", pre.max_range_m);
  const std::string downsample = p.template get<std::string>("downsample", std::string(toString(pre.downsample)));
  if (!parseDownsampleMode(downsample, pre.downsample))
    p.fail("downsample", "must be stride, voxel or none, got '" + downsample + "'");
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, pre, stride, compute_normals);
  pre.voxel_size_m = p.get("voxel_size", pre.voxel_size_m);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, pre.intrinsics, width, height, fx, fy, cx, cy);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, k, max_iterations, transformation_epsilon, min_inlier_ratio, min_correspondences);
  k.max_correspondence_distance_m = p.get("max_correspondence_distance", k.max_correspondence_distance_m);
  k.convergence_translation_m = p.get("convergence_translation", k.convergence_translation_m);
  k.convergence_rotation_rad = p.get("convergence_rotation", k.convergence_rotation_rad);
  const std::string target = p.template get<std::string>("target", std::string(toString(k.target)));
  if (!parseIcpTarget(target, k.target)) p.fail("target", "must be previous or keyframe, got '" + target + "'");
  k.keyframe_distance_m = p.get("keyframe_distance", k.keyframe_distance_m);
  k.keyframe_angle_deg = p.get("keyframe_angle_deg", k.keyframe_angle_deg);
  p.require(k.validate());
  return k;
}

/// The ICP odometry nodelet's settings: the registration's and the node's own.
struct IcpOdometryNodeConfig {
  IcpConfig icp;
  std::string base_frame = "base_link";
  std::string odom_frame = "odom";  // empty: no odometry prior (hand-held camera)
  bool intrinsics_from_camera_info = true;
  double expected_rate = 30.0;  // Hz of the clouds, for /diagnostics (half to double is fine)
  double cloud_timeout = 1.0;   // s without a cloud: ERROR in /diagnostics
  double future_stamp_tolerance = 0.5;  // s: clouds stamped further ahead of the clock are refused
  // Clouds waiting for the registration (and for tf): few, so that a slow registration skips to
  // the newest cloud online; a replay that must not drop any (a test) raises it.
  int cloud_queue_size = 2;
};

/// `Params` as for readIcpConfig() (config/icp_odometry.yaml's keys).
template <typename Params>
IcpOdometryNodeConfig readIcpOdometryNodeConfig(const Params& p) {
  IcpOdometryNodeConfig c;
  c.icp = readIcpConfig(p);
  c.base_frame = p.nonEmpty("base_frame", c.base_frame);
  c.odom_frame = p.get("odom_frame", c.odom_frame);
  if (!c.odom_frame.empty()) p.requireUniqueFrames({{"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
  c.intrinsics_from_camera_info = p.get("intrinsics_from_camera_info", c.intrinsics_from_camera_info);
  c.expected_rate = p.positive("expected_rate", c.expected_rate);
  c.cloud_timeout = p.positive("cloud_timeout", c.cloud_timeout);
  c.future_stamp_tolerance = p.nonNegative("future_stamp_tolerance", c.future_stamp_tolerance);
  c.cloud_queue_size = p.intInRange("cloud_queue_size", c.cloud_queue_size, 1, 10000);
  return c;
}

}  // namespace wheelchair_nav
