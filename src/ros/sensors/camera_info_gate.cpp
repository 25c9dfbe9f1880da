#include "wheelchair_nav/ros/sensors/camera_info_gate.hpp"

#include "wheelchair_nav/ros/sensors/depth_cloud.hpp"

namespace wheelchair_nav {

std::string CameraInfoGate::offer(const sensor_msgs::CameraInfo::ConstPtr& info, const ros::Time& now) {
  const std::string problem = info ? cameraInfoProblem(*info) : "no message";
  if (problem.empty()) {
    current_ = info;
    return "";
  }
  ++refused_;
  last_refusal_ = problem;
  last_refusal_time_ = now;
  return problem;
}

bool CameraInfoGate::recentlyRefused(const ros::Time& now, double window_s) const {
  return refused_ > 0 && (now - last_refusal_time_).toSec() <= window_s;
}

void CameraInfoGate::addValues(diagnostic_updater::DiagnosticStatusWrapper& s) const {
  s.add("camera_info refused", refused_);
  s.add("last refused camera_info", last_refusal_);
}

}  // namespace wheelchair_nav
