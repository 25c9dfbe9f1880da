// A Kinect's depth image into an organised cloud (depthImageToCloudMsg), with the latest
// camera_info: the simulator's images and a real driver's take the same path. It replaces
// depth_image_proc's point_cloud_xyz, whose image_transport plugin loading crashed the manager
// now and then when both cameras' converters started at once. A bad camera_info (NaN focal
// length, ...) is refused and the last good one kept.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <memory>
#include <mutex>

#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/sensors/camera_info_gate.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/sensors/depth_to_cloud_config_reader.hpp"

namespace wheelchair_nav {

class DepthToCloudNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    const DepthToCloudConfig config =
        readConfigOrFail(getPrivateNodeHandle(), "depth_to_cloud", &readDepthToCloudConfig<ParamReader>);
    const uint32_t queue = static_cast<uint32_t>(config.queue_size);
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("points", queue);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("camera_info", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    info_sub_ = callbacks_.subscribe(nh, "camera_info", 2, &DepthToCloudNodelet::onInfo, this);
    image_sub_ = callbacks_.subscribe(nh, "image", queue, &DepthToCloudNodelet::onImage, this);
  }

  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const std::string why = info_.offer(info, ros::Time::now()); !why.empty())
      NODELET_ERROR_THROTTLE(2.0, "depth_to_cloud: camera_info on %s refused: %s; %s", info_sub_.getTopic().c_str(),
                             why.c_str(), info_.current() ? "converting with the last good one" : "depth images wait");
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    using diagnostic_msgs::DiagnosticStatus;
    const std::string refused = "camera_info refused (" + info_.lastRefusal() + ")";
    if (!info_.current()) s.summary(DiagnosticStatus::ERROR, info_.refusedCount() ? refused : "no camera_info yet");
    else if (info_.recentlyRefused(ros::Time::now(), 5.0)) s.summary(DiagnosticStatus::WARN, refused + ": the last good one in use");
    else s.summary(DiagnosticStatus::OK, "camera_info valid");
    info_.addValues(s);
  }

  void onImage(const sensor_msgs::Image::ConstPtr& image) {
    sensor_msgs::CameraInfo::ConstPtr info;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      info = info_.current();
    }
    if (!info) {
      NODELET_WARN_THROTTLE(5.0, "depth_to_cloud: no valid camera_info yet on %s; depth images wait",
                            info_sub_.getTopic().c_str());
      return;
    }
    if (cloud_pub_.getNumSubscribers() == 0) return;
    auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
    const std::string problem = depthImageToCloudMsg(*image, *info, *cloud);
    if (!problem.empty()) {
      NODELET_ERROR_THROTTLE(5.0, "depth_to_cloud: depth image at %.3f not converted: %s", image->header.stamp.toSec(),
                             problem.c_str());
      return;
    }
    cloud_pub_.publish(cloud);
  }

  CallbackGuard callbacks_{"depth_to_cloud"};
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  std::mutex mutex_;
  CameraInfoGate info_;  // the last good camera_info
  ros::Publisher cloud_pub_;
  ros::Subscriber info_sub_, image_sub_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::DepthToCloudNodelet, nodelet::Nodelet)
