// ICP odometry (paper III-B): registers each odometry-Kinect cloud against the previous one
// (or a keyframe), seeded by the encoder motion between the two stamps moved into the camera
// frame by the extrinsic (eq. 2), and publishes the base-frame increment (eqs. 3-4) with the
// registration's covariance and Hessian. Clouds wait in a tf2_ros::MessageFilter until odom
// covers their stamp (never blocking a manager thread on tf: in one manager with the encoder
// odometry, and in lockstep, a blocking wait deadlocks); its queue (cloud_queue_size, two) drops
// stale clouds (newest wins) instead of falling behind real time.
#include <nodelet/nodelet.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>
#include <dynamic_reconfigure/server.h>
#include <tf2_ros/buffer.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/IcpOdometryConfig.h"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/icp/base_frame_icp_odometry.hpp"
#include "wheelchair_nav/sensors/frozen_frame_gate.hpp"
#include "wheelchair_nav/common/rolling_window.hpp"
#include "wheelchair_nav/ros/sensors/camera_info_gate.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"
#include "wheelchair_nav/ros/sensors/filtered_cloud_subscriber.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/static_transform_keeper.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

class IcpOdometryNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "icp_odometry", &readIcpOdometryNodeConfig<ParamReader>);
    tf_ = std::make_unique<TfListening>(nh);
    static_keeper_ = std::make_unique<StaticTransformKeeper>(nh, tf_->buffer);
    increment_pub_ = nh.advertise<IcpIncrement>("icp_odometry/increment", 10);
    // Before the subscriptions: their callbacks tick the rate checks and use the tuning.
    // Live tuning: the server starts from the loaded parameters (same names) and calls back once.
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<IcpOdometryConfig>>(reconfigure_mutex_, getPrivateNodeHandle());
    reconfigure_->setCallback(callbacks_.wrap("reconfigure", [this](IcpOdometryConfig& c, uint32_t) { onReconfigure(c); }));
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    cloud_rate_ = &diagnostics_->addRate("cloud rate", 0.5 * config_.expected_rate, 2.0 * config_.expected_rate);
    registration_rate_ =
        &diagnostics_->addRate("registration rate", 0.5 * config_.expected_rate, 2.0 * config_.expected_rate);
    diagnostics_->add("ICP odometry", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    if (config_.intrinsics_from_camera_info) {
      info_sub_ = callbacks_.subscribe(nh, "camera_info", 1, &IcpOdometryNodelet::onCameraInfo, this);
    } else {
      icp_ = std::make_unique<BaseFrameIcpOdometry>(config_.icp);
    }
    if (config_.odom_frame.empty()) {
      // No odometry to wait for.
      cloud_sub_ = callbacks_.subscribe(nh, "points", static_cast<uint32_t>(config_.cloud_queue_size), &IcpOdometryNodelet::onCloud, this);
    } else {
      clouds_ = std::make_unique<FilteredCloudSubscriber>(
          nh, "points", tf_->buffer, config_.odom_frame, static_cast<uint32_t>(config_.cloud_queue_size),
          config_.future_stamp_tolerance,
          callbacks_.wrap("points", [this](const sensor_msgs::PointCloud2::ConstPtr& msg) { onCloud(msg); }),
          callbacks_.wrap("points (dropped)", [this](const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& why) {
            NODELET_ERROR_THROTTLE(2.0, "icp_odometry: cloud at %.3f in '%s' dropped: %s", msg->header.stamp.toSec(),
                                   msg->header.frame_id.c_str(), why.c_str());
          }));
    }
    NODELET_INFO("icp_odometry: %s, target %s, prior from %s", toString(config_.icp.method),
                 config_.icp.target == IcpTarget::kKeyframe ? "keyframe" : "previous frame",
                 config_.odom_frame.empty() ? "the last increment (no odometry)" : config_.odom_frame.c_str());
  }

  void onReconfigure(const IcpOdometryConfig& c) {
    std::lock_guard<std::mutex> lock(mutex_);
    IcpConfig next = config_.icp;
    next.max_iterations = c.max_iterations;
    next.max_correspondence_distance_m = c.max_correspondence_distance;
    next.convergence_translation_m = c.convergence_translation;
    next.convergence_rotation_rad = c.convergence_rotation;
    next.min_inlier_ratio = c.min_inlier_ratio;
    next.min_correspondences = c.min_correspondences;
    next.keyframe_distance_m = c.keyframe_distance;
    next.keyframe_angle_deg = c.keyframe_angle_deg;
    const std::string why = next.validate();
    if (!why.empty()) {
      NODELET_ERROR("icp_odometry: reconfigure refused (%s); the previous thresholds stay", why.c_str());
      return;
    }
    config_.icp = next;
    if (icp_) icp_->retune(next);
    NODELET_INFO("icp_odometry: %d iterations, correspondences within %.3f m, inlier ratio >= %.2f, keyframe %.2f m / %.1f deg",
                 next.max_iterations, next.max_correspondence_distance_m, next.min_inlier_ratio, next.keyframe_distance_m,
                 next.keyframe_angle_deg);
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    // Every one is checked, so that a bad one shows in /diagnostics even after a good one.
    if (const std::string why = camera_info_.offer(info, ros::Time::now()); !why.empty()) {
      NODELET_ERROR_THROTTLE(2.0, "icp_odometry: camera_info on %s refused: %s; %s", info_sub_.getTopic().c_str(),
                             why.c_str(), icp_ ? "registering with the last good one" : "waiting for a valid one");
      return;
    }
    if (icp_) return;  // the first good one stays
    IcpConfig next = config_.icp;
    const CameraIntrinsics& K = next.preprocess.intrinsics = intrinsicsFromCameraInfo(*info);
    icp_ = std::make_unique<BaseFrameIcpOdometry>(next);
    config_.icp = next;
    NODELET_INFO("icp_odometry: intrinsics from camera_info: %dx%d, f = %.1f, %.1f", K.width, K.height, K.fx, K.fy);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    cloud_rate_->tick();
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.clouds;
    // Stamps closer than half the expected period: a burst (a driver catching up, a second
    // publisher on the topic); the registration cannot keep up and frames will be skipped.
    const double gap = (msg->header.stamp - stats_.last_stamp).toSec();
    if (!stats_.last_stamp.isZero() && gap > 0.0 && gap < 0.5 / config_.expected_rate)
      NODELET_WARN_THROTTLE(5.0, "icp_odometry: clouds %.1f ms apart, faster than the expected %.0f Hz (a burst?)",
                            1000.0 * gap, config_.expected_rate);
    stats_.last_stamp = msg->header.stamp;
    stats_.last_cloud = ros::Time::now();
    if (!icp_) {
      NODELET_WARN_THROTTLE(5.0, "icp_odometry: no camera_info yet; clouds are not registered");
      return;
    }
    const ros::Time stamp = msg->header.stamp;
    if (const std::string problem = cloudProblem(*msg); !problem.empty()) {
      ++stats_.failed;
      stats_.last_failure = "malformed cloud: " + problem;
      NODELET_ERROR_THROTTLE(5.0, "icp_odometry: malformed cloud at %.3f ignored: %s", stamp.toSec(), problem.c_str());
      return;
    }
    // The extrinsic: static, but it may appear after start-up.
    Eigen::Isometry3d T_base_camera;
    try {
      T_base_camera = toIsometry(tf_->buffer.lookupTransform(config_.base_frame, msg->header.frame_id, ros::Time(0)).transform);
    } catch (const tf2::TransformException& e) {
      ++stats_.failed;
      stats_.last_failure = "no camera extrinsic " + config_.base_frame + " -> " + msg->header.frame_id + " yet";
      NODELET_WARN_THROTTLE(2.0, "icp_odometry: no extrinsic %s -> %s yet: %s", config_.base_frame.c_str(),
                            msg->header.frame_id.c_str(), e.what());
      return;
    }
    const std::optional<Eigen::Isometry3d> T_odom_base = odomPose(stamp);

    // Processing time: conversion, preprocessing and registration (not the wait for tf).
    const auto start = std::chrono::steady_clock::now();

    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloudFromMsg(*msg, *cloud);
    if (frozen_gate_.repeatsPrevious(msg->data.data(), msg->data.size(), *cloud)) {
      ++stats_.failed;
      stats_.last_failure = "frame identical to the previous one (a frozen camera?)";
      NODELET_ERROR_THROTTLE(2.0, "icp_odometry: cloud at %.3f is identical to the previous one (a frozen camera?): not "
                             "registered, the encoders stand in", stamp.toSec());
      return;
    }
    const BaseIncrement inc = icp_->process(stamp.toSec(), cloud, T_base_camera, T_odom_base);
    const double elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const RegistrationResult& result = inc.registration;
    stats_.processing_ms.add(elapsed_ms);
    if (inc.has_increment && result.converged) {
      ++stats_.registered;
      registration_rate_->tick();
      stats_.last_failure.clear();
    } else if (!result.failure.empty()) {
      ++stats_.failed;
      stats_.last_failure = result.failure;
    }
    if (inc.restarted) ++stats_.restarts;
    if (inc.restarted)
      NODELET_WARN("icp_odometry: cloud stamp went back (a looping bag?): starting over at %.3f", stamp.toSec());

    if (inc.has_increment) {
      auto out = boost::make_shared<IcpIncrement>();
      out->header.stamp = stamp;
      out->header.frame_id = config_.base_frame;
      out->previous_stamp = ros::Time(inc.previous_stamp);
      out->increment = toTransformMsg(inc.increment);
      out->prior = toTransformMsg(inc.prior);
      toArray36(inc.covariance, out->covariance);
      toArray36(inc.information, out->information);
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
    } else if (!result.failure.empty()) {
      NODELET_WARN_THROTTLE(2.0, "icp_odometry: cloud unusable: %s", result.failure.c_str());
    }
    if (!inc.prior_from_odometry && !config_.odom_frame.empty() && icp_->hasPrevious())
      NODELET_WARN_THROTTLE(5.0, "icp_odometry: no %s -> %s at the cloud stamps; prior = last increment",
                            config_.odom_frame.c_str(), config_.base_frame.c_str());
  }

  std::optional<Eigen::Isometry3d> odomPose(const ros::Time& stamp) {
    if (config_.odom_frame.empty()) return std::nullopt;
    try {
      // The message filter let the cloud through once odom covered its stamp: no waiting here.
      return toIsometry(tf_->buffer.lookupTransform(config_.odom_frame, config_.base_frame, stamp).transform);
    } catch (const tf2::TransformException&) {
      return std::nullopt;
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double age = stats_.last_cloud.isZero() ? -1.0 : (ros::Time::now() - stats_.last_cloud).toSec();
    using diagnostic_msgs::DiagnosticStatus;
    const std::string refused = "camera_info refused (" + camera_info_.lastRefusal() + ")";
    if (!icp_ && camera_info_.refusedCount()) s.summary(DiagnosticStatus::ERROR, refused + ": clouds are not registered");
    else if (!icp_) s.summary(DiagnosticStatus::ERROR, "no camera_info yet: clouds are not registered");
    else if (stats_.last_cloud.isZero()) s.summary(DiagnosticStatus::ERROR, "no clouds yet");
    else if (age > config_.cloud_timeout)
      s.summaryf(DiagnosticStatus::ERROR, "no cloud for %.1f s: the EKF runs on encoders%s", age, recentDrop().c_str());
    else if (camera_info_.recentlyRefused(ros::Time::now(), 5.0))
      s.summary(DiagnosticStatus::WARN, refused + ": registering with the last good one");
    else if (!stats_.last_failure.empty()) s.summary(DiagnosticStatus::WARN, "last frame not registered: " + stats_.last_failure);
    else if (stats_.restarts > reported_restarts_)
      s.summary(DiagnosticStatus::WARN, "cloud stamps went back (a looping bag?): started over");
    else s.summary(DiagnosticStatus::OK, "registering");
    reported_restarts_ = stats_.restarts;
    s.add("clouds", stats_.clouds);
    s.add("registered", stats_.registered);
    s.add("not registered", stats_.failed);
    s.add("restarts (time went back)", stats_.restarts);
    s.add("last cloud age [s]", age);
    s.add("processing p50 [ms]", stats_.processing_ms.percentile(0.5));
    s.add("processing p95 [ms]", stats_.processing_ms.percentile(0.95));
    s.add("last failure", stats_.last_failure);
    camera_info_.addValues(s);
    if (clouds_) {
      s.add("clouds dropped before registration", clouds_->dropped());
      s.add("last drop", clouds_->lastDrop());
    }
  }

  /// "; clouds dropped: why" when the last drop came after the last registered cloud.
  std::string recentDrop() const {
    if (!clouds_) return "";
    return clouds_->dropNoteSince(stats_.last_cloud);
  }

  IcpOdometryNodeConfig config_;
  CallbackGuard callbacks_{"icp_odometry"};
  std::mutex mutex_;
  CameraInfoGate camera_info_;  // the camera_info the ICP was built with, and what was refused
  FrozenFrameGate frozen_gate_;  // a camera repeating its last frame
  struct Stats {
    size_t clouds = 0, registered = 0, failed = 0, restarts = 0;
    ros::Time last_cloud;  // arrival (sim) time
    ros::Time last_stamp;  // the cloud's stamp
    std::string last_failure;
    RollingWindow processing_ms{300};  // about 10 s of frames
  } stats_;
  size_t reported_restarts_ = 0;  // stats_.restarts at the last diagnostics report
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<IcpOdometryConfig>> reconfigure_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  diagnostic_updater::FrequencyStatus* cloud_rate_ = nullptr;         // owned by diagnostics_
  diagnostic_updater::FrequencyStatus* registration_rate_ = nullptr;  // owned by diagnostics_
  std::unique_ptr<BaseFrameIcpOdometry> icp_;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  std::unique_ptr<StaticTransformKeeper> static_keeper_;
  ros::Publisher increment_pub_;
  ros::Subscriber cloud_sub_, info_sub_;
  std::unique_ptr<FilteredCloudSubscriber> clouds_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::IcpOdometryNodelet, nodelet::Nodelet)
