#pragma once
// Clouds that wait in a tf2_ros::MessageFilter until `target_frame` covers their stamp, with
// what the filter alone does not give: clouds stamped in the future are refused at once
// (waiting, they would push the good ones out of the queue), and every drop is explained in
// words a user can act on (the filter itself says "unknown" for most).
#include <message_filters/subscriber.h>
#include <ros/node_handle.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "wheelchair_nav/ros/common/guarded_callback.hpp"

namespace wheelchair_nav {

/// "frame 'x' unknown to tf", "stamped 30.0 s in the past: older than the tf buffer", "no
/// odom -> x at its stamp in time (tf late, ...)", ... for a message the filter dropped.
std::string tfFilterDropReason(tf2_ros::Buffer& buffer, const std::string& target_frame,
                               const std_msgs::Header& header,
                               tf2_ros::filter_failure_reasons::FilterFailureReason reason, const ros::Time& now);

/// "" when the stamp is at most `tolerance_s` ahead of now, else "stamped 5.0 s in the future".
std::string futureStampProblem(const ros::Time& stamp, const ros::Time& now, double tolerance_s);

class FilteredCloudSubscriber {
 public:
  using CloudCallback = std::function<void(const sensor_msgs::PointCloud2::ConstPtr&)>;
  /// Called for every cloud dropped, with why (on a callback thread of `nh`).
  using DropCallback = std::function<void(const sensor_msgs::PointCloud2::ConstPtr&, const std::string& why)>;

  FilteredCloudSubscriber(ros::NodeHandle& nh, const std::string& topic, tf2_ros::Buffer& buffer,
                          const std::string& target_frame, uint32_t queue_size, double future_tolerance_s,
                          CloudCallback on_cloud, DropCallback on_drop);

  size_t dropped() const;
  /// Why the last cloud was dropped ("" if none was).
  std::string lastDrop() const;
  /// "; clouds dropped: why" when the last drop came at or after `since`, else "" (for a
  /// diagnostics summary that says the input stopped).
  std::string dropNoteSince(const ros::Time& since) const;

 private:
  void onRaw(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void drop(const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& why);

  CallbackGuard callbacks_{"cloud subscriber"};  // its own callbacks (the caller guards on_cloud, on_drop)
  tf2_ros::Buffer& buffer_;
  std::string target_frame_;
  double future_tolerance_s_;
  DropCallback on_drop_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::PointCloud2>> filter_;
  ros::Subscriber sub_;
  mutable std::mutex mutex_;
  size_t dropped_ = 0;
  std::string last_drop_;
  ros::Time last_drop_time_;
};

}  // namespace wheelchair_nav
