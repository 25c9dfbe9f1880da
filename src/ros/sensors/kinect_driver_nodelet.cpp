// A Kinect v1 depth driver over Debian's libfreenect (Debian 12 has no ROS Kinect driver):
// <camera>/depth/image_raw (REP-118: 16UC1 mm or 32FC1 m) and <camera>/depth/camera_info (the
// factory Kinect v1 depth intrinsics, or a calibration file), the static <camera>_link ->
// optical frame transform, /diagnostics (device lost, frame rate). libfreenect's event loop
// runs on a thread of its own; when the device goes silent or errors (unplugged) it is closed
// and reopened every reconnect_interval. Images are stamped on arrival: a driver is where
// stamps begin. Under fakenect (FAKENECT_PATH) the same code replays a recording.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "wheelchair_nav/sensors/kinect/kinect_driver_config.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"
#include "wheelchair_nav/sensors/kinect/freenect_depth_stream.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

class KinectDriverNodelet : public nodelet::Nodelet {
 public:
  ~KinectDriverNodelet() override {
    stop_ = true;
    if (events_.joinable()) events_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "kinect_driver", [](const ParamReader& p) {
      return readKinectDriverConfig(p, std::getenv("FAKENECT_PATH") != nullptr);
    });
    converter_ = std::make_unique<KinectDepthConverter>(config_.disparity);
    watchdog_ = std::make_unique<KinectStreamWatchdog>(config_.watchdog);
    image_pub_ = nh.advertise<sensor_msgs::Image>(config_.camera + "/depth/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(config_.camera + "/depth/camera_info", 2);
    info_template_ = cameraInfo(config_);
    // What it will publish, checked as its readers check it: a bad calibration stops it here.
    if (const std::string problem = cameraInfoProblem(info_template_); !problem.empty()) {
      NODELET_FATAL("kinect_driver: the camera_info from %s is unusable: %s", config_.calibration_source.c_str(), problem.c_str());
      throw ParameterError("parameter 'camera_info_url' (" + config_.calibration_source + "): " + problem);
    }
    if (config_.publish_optical_tf) {
      geometry_msgs::TransformStamped t = tf2::eigenToTransform(linkToOptical());
      t.header.frame_id = config_.link_frame;
      t.child_frame_id = config_.frame_id;
      static_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
      static_broadcaster_->sendTransform(t);
    }
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("Kinect " + config_.camera, [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    NODELET_INFO("kinect_driver: device %d -> %s (%s, %s from %s depth), %s", config_.device_index,
                 image_pub_.getTopic().c_str(), config_.frame_id.c_str(),
                 config_.encoding == DepthImageEncoding::kMillimetres16UC1 ? "16UC1 mm" : "32FC1 m",
                 config_.depth_format == KinectDepthFormat::kMillimetres ? "the device's mm" : "11-bit",
                 config_.calibration_source.c_str());
    events_ = std::thread(callbacks_.wrap("device events", [this] { runEvents(); }));
  }

  static sensor_msgs::CameraInfo cameraInfo(const KinectDriverConfig& c) {
    const CameraCalibration& cal = c.calibration;
    const CameraIntrinsics& K = cal.intrinsics;
    sensor_msgs::CameraInfo info;
    info.header.frame_id = c.frame_id;
    info.width = K.width;
    info.height = K.height;
    info.distortion_model = cal.distortion_model;
    info.D = cal.distortion.empty() ? std::vector<double>(5, 0.0) : cal.distortion;
    info.K = {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
    std::copy(cal.rectification.begin(), cal.rectification.end(), info.R.begin());
    if (cal.has_projection) std::copy(cal.projection.begin(), cal.projection.end(), info.P.begin());
    else info.P = {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0};
    return info;
  }

  static double steadyNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  /// libfreenect's event loop, opening and reopening the device as the watchdog says.
  void runEvents() {
    while (!stop_ && ros::ok()) {
      const double now = steadyNow();
      if (!stream_) {
        bool due;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          due = watchdog_->reconnectDue(now);
        }
        if (due) open(now);
        else std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      if (!stream_->processEvents(0.1)) {
        lose(steadyNow(), "libfreenect reported a USB error (unplugged?)");
        continue;
      }
      bool stalled;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stalled = watchdog_->stalled(steadyNow());
      }
      if (stalled) {
        char why[96];
        std::snprintf(why, sizeof(why), "no depth frame for %.1f s (unplugged, or the USB bus saturated?)",
                      config_.watchdog.frame_timeout);
        lose(steadyNow(), why);
      }
    }
    stream_.reset();
  }

  void open(double now) {
    try {
      stream_ = std::make_unique<FreenectDepthStream>(
          config_.device_index, config_.depth_format,
          [this](const uint16_t* pixels, size_t count, uint32_t) { onFrame(pixels, count); });
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      watchdog_->closed(now, e.what());
      NODELET_ERROR_THROTTLE(10.0, "kinect_driver: %s; retrying every %.1f s", e.what(),
                             config_.watchdog.reconnect_interval);
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    watchdog_->opened(now);
    NODELET_INFO("kinect_driver: Kinect %d open, depth streaming (%s)", config_.device_index, config_.camera.c_str());
  }

  void lose(double now, const std::string& why) {
    stream_.reset();
    std::lock_guard<std::mutex> lock(mutex_);
    const bool was_streaming = watchdog_->state() == KinectStreamWatchdog::State::kStreaming;
    watchdog_->closed(now, why);
    if (was_streaming)
      NODELET_ERROR("kinect_driver: Kinect %d lost: %s; reopening every %.1f s", config_.device_index, why.c_str(),
                    config_.watchdog.reconnect_interval);
    else
      NODELET_ERROR_THROTTLE(10.0, "kinect_driver: Kinect %d opened but sends nothing: %s; retrying every %.1f s",
                             config_.device_index, why.c_str(), config_.watchdog.reconnect_interval);
  }

  void onFrame(const uint16_t* pixels, size_t count) {
    const ros::Time stamp = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      watchdog_->frame(steadyNow());
    }
    if (image_pub_.getNumSubscribers() == 0 && info_pub_.getNumSubscribers() == 0) return;
    const CameraIntrinsics& K = config_.calibration.intrinsics;
    if (count != static_cast<size_t>(K.width) * K.height) {
      NODELET_ERROR_THROTTLE(5.0, "kinect_driver: a %zu-pixel frame is not %d x %d; dropped", count, K.width, K.height);
      return;
    }
    auto image = boost::make_shared<sensor_msgs::Image>();
    image->header.stamp = stamp;
    image->header.frame_id = config_.frame_id;
    image->width = K.width;
    image->height = K.height;
    image->is_bigendian = 0;
    if (config_.encoding == DepthImageEncoding::kMillimetres16UC1) {
      image->encoding = sensor_msgs::image_encodings::TYPE_16UC1;
      image->step = K.width * sizeof(uint16_t);
      converter_->toMillimetres(config_.depth_format, pixels, count, mm_);
      image->data.resize(count * sizeof(uint16_t));
      std::memcpy(image->data.data(), mm_.data(), image->data.size());
    } else {
      image->encoding = sensor_msgs::image_encodings::TYPE_32FC1;
      image->step = K.width * sizeof(float);
      converter_->toMetres(config_.depth_format, pixels, count, metres_);
      image->data.resize(count * sizeof(float));
      std::memcpy(image->data.data(), metres_.data(), image->data.size());
    }
    auto info = boost::make_shared<sensor_msgs::CameraInfo>(info_template_);
    info->header = image->header;
    info_pub_.publish(info);
    image_pub_.publish(image);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = steadyNow();
    const KinectStreamWatchdog& w = *watchdog_;
    using diagnostic_msgs::DiagnosticStatus;
    const double rate = w.frameRate(now);
    switch (w.state()) {
      case KinectStreamWatchdog::State::kClosed:
        s.summaryf(DiagnosticStatus::ERROR, "%s: %s", w.losses() > 0 ? "device lost" : "no device",
                   w.lastProblem().empty() ? "not opened yet" : w.lastProblem().c_str());
        break;
      case KinectStreamWatchdog::State::kWaiting:
        s.summaryf(DiagnosticStatus::WARN, "opened, no depth frame yet (%.1f s)", w.silence(now));
        break;
      case KinectStreamWatchdog::State::kStreaming:
        if (w.rateOff(now))
          s.summaryf(DiagnosticStatus::WARN, "depth at %.1f Hz, expected %.0f Hz", rate, config_.watchdog.expected_rate);
        else s.summary(DiagnosticStatus::OK, "streaming");
        break;
    }
    s.add("device index", config_.device_index);
    s.add("frame rate [Hz]", rate);
    s.add("frames", w.frames());
    s.add("times lost", w.losses());
    s.add("open attempts", w.openAttempts());
    s.add("last frame age [s]", w.silence(now));
    s.add("last problem", w.lastProblem());
    s.add("intrinsics", config_.calibration_source);
  }

  KinectDriverConfig config_;
  std::unique_ptr<KinectDepthConverter> converter_;
  std::mutex mutex_;  // watchdog_: the event thread and the diagnostics timer
  std::unique_ptr<KinectStreamWatchdog> watchdog_;
  std::unique_ptr<FreenectDepthStream> stream_;  // the event thread's only
  std::vector<uint16_t> mm_;    // the event thread's conversion buffers
  std::vector<float> metres_;
  sensor_msgs::CameraInfo info_template_;
  ros::Publisher image_pub_, info_pub_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_broadcaster_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  CallbackGuard callbacks_{"kinect_driver"};
  std::atomic<bool> stop_{false};
  std::thread events_;  // last: joined in the destructor before the members it uses go
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::KinectDriverNodelet, nodelet::Nodelet)
