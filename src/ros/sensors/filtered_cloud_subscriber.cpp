#include "wheelchair_nav/ros/sensors/filtered_cloud_subscriber.hpp"

#include <cstdio>
#include <limits>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

namespace {
std::string secondsText(const char* format, double seconds) {
  char text[96];
  std::snprintf(text, sizeof text, format, seconds);
  return text;
}
}  // namespace

// The one freshness rule (stamp_freshness.hpp); age is the tf filter's to judge here.
std::string futureStampProblem(const ros::Time& stamp, const ros::Time& now, double tolerance_s) {
  const StampFreshness ahead_only{std::numeric_limits<double>::infinity(), tolerance_s};
  if (stampAge(now.toSec(), stamp.toSec(), ahead_only) != StampAge::kFuture) return "";
  return secondsText("stamped %.1f s in the future", (stamp - now).toSec());
}

std::string tfFilterDropReason(tf2_ros::Buffer& buffer, const std::string& target_frame,
                               const std_msgs::Header& header,
                               tf2_ros::filter_failure_reasons::FilterFailureReason reason, const ros::Time& now) {
  namespace why = tf2_ros::filter_failure_reasons;
  std::string frame = header.frame_id;
  if (!frame.empty() && frame[0] == '/') frame.erase(0, 1);
  if (reason == why::EmptyFrameID || frame.empty()) return "empty frame_id";
  if (!buffer._frameExists(frame)) return "frame '" + frame + "' unknown to tf";
  if (!buffer.canTransform(target_frame, frame, ros::Time(0)))
    return "no " + target_frame + " -> " + frame + " in tf yet";
  const double behind = (now - header.stamp).toSec();
  if (reason == why::OutTheBack || behind > buffer.getCacheLength().toSec())
    return secondsText("stamped %.1f s in the past: older than the tf buffer", behind);
  if (behind < 0.0) return secondsText("stamped %.1f s in the future", -behind);
  return "no " + target_frame + " -> " + frame + " at its stamp in time (tf late, the queue moved on)";
}

FilteredCloudSubscriber::FilteredCloudSubscriber(ros::NodeHandle& nh, const std::string& topic, tf2_ros::Buffer& buffer,
                                                 const std::string& target_frame, uint32_t queue_size,
                                                 double future_tolerance_s, CloudCallback on_cloud, DropCallback on_drop)
    : buffer_(buffer), target_frame_(target_frame), future_tolerance_s_(future_tolerance_s), on_drop_(std::move(on_drop)) {
  filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::PointCloud2>>(buffer, target_frame, queue_size, nh);
  filter_->registerCallback(std::move(on_cloud));
  filter_->registerFailureCallback(callbacks_.wrap(
      topic + " (tf filter failure)",
      [this](const sensor_msgs::PointCloud2::ConstPtr& msg, tf2_ros::filter_failure_reasons::FilterFailureReason reason) {
        drop(msg, tfFilterDropReason(buffer_, target_frame_, msg->header, reason, ros::Time::now()));
      }));
  // Queue of one at the socket: the filter's queue is where clouds wait for tf.
  sub_ = callbacks_.subscribe(nh, topic, 1, &FilteredCloudSubscriber::onRaw, this);
}

void FilteredCloudSubscriber::onRaw(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  const std::string future = futureStampProblem(msg->header.stamp, ros::Time::now(), future_tolerance_s_);
  if (!future.empty()) {
    drop(msg, future);
    return;
  }
  filter_->add(msg);
}

void FilteredCloudSubscriber::drop(const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++dropped_;
    last_drop_ = why;
    last_drop_time_ = ros::Time::now();
  }
  if (on_drop_) on_drop_(msg, why);
}

size_t FilteredCloudSubscriber::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::string FilteredCloudSubscriber::dropNoteSince(const ros::Time& since) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !last_drop_.empty() && last_drop_time_ >= since ? "; clouds dropped: " + last_drop_ : "";
}

std::string FilteredCloudSubscriber::lastDrop() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_drop_;
}

}  // namespace wheelchair_nav
