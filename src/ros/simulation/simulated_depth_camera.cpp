#include "wheelchair_nav/ros/simulation/simulated_depth_camera.hpp"

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>

namespace wheelchair_nav {
namespace {

geometry_msgs::TransformStamped stampedTransform(const Eigen::Isometry3d& T, const std::string& parent,
                                                 const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg = tf2::eigenToTransform(T);
  msg.header.frame_id = parent;
  msg.header.stamp = stamp;
  msg.child_frame_id = child;
  return msg;
}

}  // namespace

SimulatedDepthCamera::SimulatedDepthCamera(ros::NodeHandle& nh, const TriangleMesh& world, const CameraMount& mount,
                                           const CameraMount& told, const std::string& base_frame, uint64_t seed)
    : mount_(mount), told_(told), base_frame_(base_frame) {
  kinect_ = std::make_unique<SimulatedKinect>(world, mount.intrinsics, mount.noise, mount.T_base_link, seed);
  image_pub_ = nh.advertise<sensor_msgs::Image>(mount.name + "/depth/image_raw", 2);
  info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(mount.name + "/depth/camera_info", 2);
}

std::vector<geometry_msgs::TransformStamped> SimulatedDepthCamera::extrinsics(const ros::Time& stamp) const {
  return {stampedTransform(told_.T_base_link, base_frame_, mount_.name + "_link", stamp),
          stampedTransform(linkToOptical(), mount_.name + "_link", mount_.name + "_depth_optical_frame", stamp)};
}

std::string SimulatedDepthCamera::mountDifference() const {
  const Eigen::Isometry3d error = told_.T_base_link.inverse() * mount_.T_base_link;
  const double metres = error.translation().norm();
  const double degrees = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
  if (!(metres > 1e-6 || degrees > 1e-4)) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: the chair profile's mount (published on tf_static) is %.3f m / %.3f deg off the platform's "
                "true one (rendered)",
                mount_.name.c_str(), metres, degrees);
  return text;
}

void SimulatedDepthCamera::publish(const ros::Time& stamp, const Pose2D& base_pose, const FaultInjector& faults,
                                   double since_start, bool depth_lost, double now, double send_at) {
  if (image_pub_.getNumSubscribers() == 0 && info_pub_.getNumSubscribers() == 0) return;
  const DepthFrameFaults frame = faults.depthFrame(stamp.toSec(), since_start, !last_data_.empty(),
                                                   depth_lost || faults.cameraBlind(mount_.name, since_start));
  const CameraIntrinsics& K = kinect_->intrinsics();
  auto image = boost::make_shared<sensor_msgs::Image>();
  image->header.stamp = frame.restamped ? ros::Time(frame.stamp) : stamp;
  image->header.frame_id = frame.wrong_frame ? "no_such_camera_frame" : mount_.name + "_depth_optical_frame";
  image->width = K.width;
  image->height = K.height;
  image->encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image->is_bigendian = 0;
  image->step = K.width * sizeof(uint16_t);
  using Content = DepthFrameFaults::Content;
  if (frame.content == Content::kFrozen) {
    image->data = last_data_;  // the camera keeps sending its last frame
  } else if (frame.content == Content::kNan) {
    image->encoding = sensor_msgs::image_encodings::TYPE_32FC1;
    image->step = K.width * sizeof(float);
    const std::vector<float> nan(static_cast<size_t>(K.width) * K.height, std::numeric_limits<float>::quiet_NaN());
    image->data.resize(nan.size() * sizeof(float));
    std::memcpy(image->data.data(), nan.data(), image->data.size());
  } else if (frame.content == Content::kEmpty) {
    image->width = image->height = image->step = 0;
  } else {
    const std::vector<uint16_t>& depth = kinect_->capture(base_pose);
    image->data.resize(depth.size() * sizeof(uint16_t));
    if (frame.zeroed) std::fill(image->data.begin(), image->data.end(), 0);
    else std::memcpy(image->data.data(), depth.data(), image->data.size());
    last_data_ = image->data;
  }

  auto info = boost::make_shared<sensor_msgs::CameraInfo>();
  info->header = image->header;
  info->width = K.width;
  info->height = K.height;
  info->distortion_model = "plumb_bob";
  info->D.assign(5, 0.0);
  info->K = {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
  info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info->P = {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0};
  Held rendered{send_at, stamp.toSec(), image, info};
  if (send_at <= now && held_.empty()) send(rendered);
  else held_.push_back(std::move(rendered));  // in order: send_at never decreases (SensorClock)
}

void SimulatedDepthCamera::release(double now) {
  while (!held_.empty() && held_.front().send_at <= now) {
    send(held_.front());
    held_.pop_front();
  }
}

void SimulatedDepthCamera::send(const Held& frame) {
  info_pub_.publish(frame.info);
  image_pub_.publish(frame.image);
  last_sent_stamp_ = frame.stamp;
}

}  // namespace wheelchair_nav
