#pragma once
// The camera_info a nodelet works with: each one offered is checked (cameraInfoProblem) and a
// bad one refused, keeping the last good one (or none); what was refused, and when, for the
// nodelet's log and /diagnostics. Not thread-safe: the caller holds its own lock.
#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>

#include <string>

namespace wheelchair_nav {

class CameraInfoGate {
 public:
  /// "" and `info` becomes the current one, or why it is refused (the current one stays).
  /// `now`: the arrival time, for recentlyRefused.
  std::string offer(const sensor_msgs::CameraInfo::ConstPtr& info, const ros::Time& now);

  /// The last good camera_info, or null.
  const sensor_msgs::CameraInfo::ConstPtr& current() const { return current_; }
  size_t refusedCount() const { return refused_; }
  /// Why the last refused one was refused ("" if none was).
  const std::string& lastRefusal() const { return last_refusal_; }
  /// A camera_info was refused within `window_s` before `now`.
  bool recentlyRefused(const ros::Time& now, double window_s) const;
  /// The keys "camera_info refused" (count) and "last refused camera_info" (why).
  void addValues(diagnostic_updater::DiagnosticStatusWrapper& s) const;

 private:
  sensor_msgs::CameraInfo::ConstPtr current_;
  size_t refused_ = 0;
  std::string last_refusal_;
  ros::Time last_refusal_time_;
};

}  // namespace wheelchair_nav
