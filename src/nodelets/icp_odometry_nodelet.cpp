// ICP odometry (paper III-B): registers each odometry-Kinect cloud against the previous one
// (or a keyframe), seeded by the encoder motion between the two stamps moved into the camera
// frame by the extrinsic (eq. 2), and publishes the base-frame increment (eqs. 3-4) with the
// registration's covariance and Hessian. A queue of one cloud makes it drop stale clouds
// (newest wins) instead of falling behind real time.
#include <nodelet/nodelet.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/core/icp_odometry.hpp"
#include "wheelchair_nav/ros/param_reader.hpp"
#include "wheelchair_nav/ros/transform_conversions.hpp"

namespace wheelchair_nav {

struct IcpOdometryNodeConfig {
  IcpConfig icp;
  std::string base_frame = "base_link";
  std::string odom_frame = "odom";  // empty: no odometry prior (hand-held camera)
  bool intrinsics_from_camera_info = true;
  double tf_timeout = 0.05;         // s to wait for odom at a cloud's stamp
};

class IcpOdometryNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "icp_odometry", &readConfig);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    increment_pub_ = nh.advertise<IcpIncrement>("icp_odometry/increment", 10);
    if (config_.intrinsics_from_camera_info) {
      info_sub_ = nh.subscribe("camera_info", 1, &IcpOdometryNodelet::onCameraInfo, this);
    } else {
      icp_ = std::make_unique<IcpOdometry>(config_.icp);
    }
    // Queue of one: a slow registration skips to the newest cloud.
    cloud_sub_ = nh.subscribe("points", 1, &IcpOdometryNodelet::onCloud, this);
    NODELET_INFO("icp_odometry: %s, target %s, prior from %s", toString(config_.icp.method),
                 config_.icp.target == IcpTarget::kKeyframe ? "keyframe" : "previous frame",
                 config_.odom_frame.empty() ? "the last increment (no odometry)" : config_.odom_frame.c_str());
  }

  static IcpOdometryNodeConfig readConfig(const ParamReader& p) {
    IcpOdometryNodeConfig c;
    IcpConfig& k = c.icp;
    const std::string method = p.get<std::string>("method", toString(k.method));
    if (!parseIcpMethod(method, k.method)) p.fail("method", "unknown method '" + method + "'");
    PreprocessConfig& pre = k.preprocess;
    pre.min_range_m = p.get("min_range", pre.min_range_m);
    pre.max_range_m = p.get("max_range", pre.max_range_m);
    const std::string downsample = p.get<std::string>("downsample", "stride");
    if (downsample == "stride") pre.downsample = DownsampleMode::kOrganizedStride;
    else if (downsample == "voxel") pre.downsample = DownsampleMode::kVoxel;
    else if (downsample == "none") pre.downsample = DownsampleMode::kNone;
    else p.fail("downsample", "must be stride, voxel or none, got '" + downsample + "'");
    pre.stride = p.get("stride", pre.stride);
    pre.voxel_size_m = p.get("voxel_size", pre.voxel_size_m);
    pre.compute_normals = p.get("compute_normals", pre.compute_normals);
    CameraIntrinsics& K = pre.intrinsics;
    K.width = p.get("width", K.width);
    K.height = p.get("height", K.height);
    K.fx = p.get("fx", K.fx);
    K.fy = p.get("fy", K.fy);
    K.cx = p.get("cx", K.cx);
    K.cy = p.get("cy", K.cy);
    k.max_iterations = p.get("max_iterations", k.max_iterations);
    k.max_correspondence_distance_m = p.get("max_correspondence_distance", k.max_correspondence_distance_m);
    k.transformation_epsilon = p.get("transformation_epsilon", k.transformation_epsilon);
    k.min_inlier_ratio = p.get("min_inlier_ratio", k.min_inlier_ratio);
    k.min_correspondences = p.get("min_correspondences", k.min_correspondences);
    const std::string target = p.get<std::string>("target", "previous");
    if (target == "previous") k.target = IcpTarget::kPreviousFrame;
    else if (target == "keyframe") k.target = IcpTarget::kKeyframe;
    else p.fail("target", "must be previous or keyframe, got '" + target + "'");
    k.keyframe_distance_m = p.get("keyframe_distance", k.keyframe_distance_m);
    k.keyframe_angle_deg = p.get("keyframe_angle_deg", k.keyframe_angle_deg);
    p.require(k.validate());
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    c.odom_frame = p.get("odom_frame", c.odom_frame);
    if (!c.odom_frame.empty())
      ParamReader::requireUniqueFrames({{"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
    c.intrinsics_from_camera_info = p.get("intrinsics_from_camera_info", c.intrinsics_from_camera_info);
    c.tf_timeout = p.nonNegative("tf_timeout", c.tf_timeout);
    return c;
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (icp_) return;
    if (info->K[0] <= 0.0 || info->K[4] <= 0.0 || info->width == 0 || info->height == 0) {
      NODELET_ERROR_THROTTLE(5.0, "icp_odometry: camera_info has no valid intrinsics; waiting for a valid one");
      return;
    }
    CameraIntrinsics& K = config_.icp.preprocess.intrinsics;
    K.width = info->width;
    K.height = info->height;
    K.fx = info->K[0];
    K.fy = info->K[4];
    K.cx = info->K[2];
    K.cy = info->K[5];
    icp_ = std::make_unique<IcpOdometry>(config_.icp);
    NODELET_INFO("icp_odometry: intrinsics from camera_info: %dx%d, f = %.1f, %.1f", K.width, K.height, K.fx, K.fy);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!icp_) {
      NODELET_WARN_THROTTLE(5.0, "icp_odometry: no camera_info yet; clouds are not registered");
      return;
    }
    const ros::Time stamp = msg->header.stamp;
    if (!previous_stamp_.isZero() && stamp <= previous_stamp_) {
      NODELET_WARN("icp_odometry: cloud stamp went back by %.3f s (a looping bag?): starting over",
                   (previous_stamp_ - stamp).toSec());
      resetTrack();
    }
    // The extrinsic: static, but it may appear after start-up.
    Eigen::Isometry3d T_base_camera;
    try {
      T_base_camera = toIsometry(tf_buffer_->lookupTransform(config_.base_frame, msg->header.frame_id, ros::Time(0)).transform);
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "icp_odometry: no extrinsic %s -> %s yet: %s", config_.base_frame.c_str(),
                            msg->header.frame_id.c_str(), e.what());
      return;
    }
    // Eq. 2: the encoder motion between the two stamps, moved into the camera frame.
    std::optional<Eigen::Isometry3d> T_odom_base = odomPose(stamp);
    Eigen::Isometry3d prior_base = last_increment_;
    bool prior_from_odometry = false;
    if (T_odom_base && previous_odom_base_) {
      prior_base = previous_odom_base_->inverse() * *T_odom_base;
      prior_from_odometry = true;
    }
    const Eigen::Isometry3d prior_camera = T_base_camera.inverse() * prior_base * T_base_camera;

    // Processing time: conversion, preprocessing and registration (not the wait for tf).
    const auto start = std::chrono::steady_clock::now();
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::fromROSMsg(*msg, *cloud);
    const RegistrationResult result = icp_->registerCloud(cloud, prior_camera);
    const double elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    if (!result.first_frame) {
      // Eqs. 3-4: the camera-frame motion back into the base frame, covariance alike.
      const Eigen::Isometry3d increment = result.converged ? T_base_camera * result.T_prev_curr * T_base_camera.inverse()
                                                           : prior_base;
      const Eigen::Matrix<double, 6, 6> Ad = adjoint(T_base_camera);
      const Eigen::Matrix<double, 6, 6> Ad_inv = adjoint(T_base_camera.inverse());
      auto out = boost::make_shared<IcpIncrement>();
      out->header.stamp = stamp;
      out->header.frame_id = config_.base_frame;
      out->previous_stamp = previous_stamp_;
      out->increment = toTransformMsg(increment);
      out->prior = toTransformMsg(prior_base);
      toArray36(Ad * result.covariance * Ad.transpose(), out->covariance);
      toArray36(Ad_inv.transpose() * result.information * Ad_inv, out->information);
      out->fitness = result.fitness;
      out->inlier_ratio = result.inlier_ratio;
      out->iterations = result.iterations;
      out->converged = result.converged;
      out->source_points = static_cast<int>(result.source_points);
      out->target_points = static_cast<int>(result.target_points);
      out->processing_ms = elapsed_ms;
      increment_pub_.publish(out);
      if (!result.converged)
        NODELET_WARN_THROTTLE(2.0, "icp_odometry: registration failed (%s); the encoders stand in", result.failure.c_str());
      last_increment_ = increment;
    } else if (!result.failure.empty()) {
      NODELET_WARN_THROTTLE(2.0, "icp_odometry: cloud unusable: %s", result.failure.c_str());
    }
    if (!prior_from_odometry && !config_.odom_frame.empty())
      NODELET_WARN_THROTTLE(5.0, "icp_odometry: no %s -> %s at the cloud stamps; prior = last increment",
                            config_.odom_frame.c_str(), config_.base_frame.c_str());
    if (result.first_frame && !result.failure.empty()) return;  // nothing became the target
    previous_stamp_ = stamp;
    previous_odom_base_ = T_odom_base;
  }

  std::optional<Eigen::Isometry3d> odomPose(const ros::Time& stamp) {
    if (config_.odom_frame.empty()) return std::nullopt;
    try {
      return toIsometry(tf_buffer_->lookupTransform(config_.odom_frame, config_.base_frame, stamp,
                                                    ros::Duration(config_.tf_timeout)).transform);
    } catch (const tf2::TransformException&) {
      return std::nullopt;
    }
  }

  void resetTrack() {
    icp_->reset();
    previous_stamp_ = ros::Time();
    previous_odom_base_.reset();
    last_increment_ = Eigen::Isometry3d::Identity();
  }

  IcpOdometryNodeConfig config_;
  std::mutex mutex_;
  std::unique_ptr<IcpOdometry> icp_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher increment_pub_;
  ros::Subscriber cloud_sub_, info_sub_;
  ros::Time previous_stamp_;
  std::optional<Eigen::Isometry3d> previous_odom_base_;
  Eigen::Isometry3d last_increment_ = Eigen::Isometry3d::Identity();
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::IcpOdometryNodelet, nodelet::Nodelet)
