#pragma once
// Keeps the static transforms (the camera extrinsics) in a nodelet's tf2 buffer across a time
// jump. tf2_ros's TransformListener clears its buffer when time goes back (a looping bag); a
// bag's /tf_static can arrive just before that clear at the start of a pass and is then lost
// until the next pass, and the clouds waiting in a MessageFilter for camera -> odom wait in vain
// (the replay rostest saw the ICP stall for 30 s). This remembers every /tf_static transform and
// puts back any the buffer no longer has.
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include <map>
#include <mutex>
#include <string>

#include "wheelchair_nav/ros/common/guarded_callback.hpp"

namespace wheelchair_nav {

class StaticTransformKeeper {
 public:
  StaticTransformKeeper(ros::NodeHandle& nh, tf2_ros::Buffer& buffer) : buffer_(buffer) {
    sub_ = callbacks_.subscribe(nh, "/tf_static", 10, &StaticTransformKeeper::onStatic, this);
    // Wall time: sim time may be paused or jumping when this is needed.
    timer_ = callbacks_.wallTimer(nh, "restore", ros::WallDuration(0.2), &StaticTransformKeeper::restore, this);
  }
  /// How many transforms were put back so far.
  size_t restored() const { return restored_; }

 private:
  void onStatic(const tf2_msgs::TFMessage::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : msg->transforms) kept_[t.child_frame_id] = t;
  }

  void restore(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [child, t] : kept_) {
      if (buffer_.canTransform(t.header.frame_id, child, ros::Time(0))) continue;
      buffer_.setTransform(t, "static_transform_keeper", true);
      ++restored_;
      ROS_WARN_THROTTLE(5.0, "static %s -> %s was gone from the tf buffer (time went back?): restored",
                        t.header.frame_id.c_str(), child.c_str());
    }
  }

  tf2_ros::Buffer& buffer_;
  CallbackGuard callbacks_{"static_transform_keeper"};
  std::mutex mutex_;
  std::map<std::string, geometry_msgs::TransformStamped> kept_;
  size_t restored_ = 0;
  ros::Subscriber sub_;
  ros::WallTimer timer_;
};

}  // namespace wheelchair_nav
