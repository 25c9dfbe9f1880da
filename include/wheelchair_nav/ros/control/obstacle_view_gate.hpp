#pragma once
// Whether an obstacle camera's cloud is a view of what is ahead at all. A covered lens, a
// surface nearer than the Kinect's 0.5 m minimum, an empty or all-NaN cloud has no points in the
// corridor, and a frozen camera repeats the last frame: neither may refresh the view ("nothing
// ahead" or "still nothing new"); the last real view ages out and forward motion stops.
#include <Eigen/Core>
#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

#include "wheelchair_nav/control/obstacle_stop.hpp"
#include "wheelchair_nav/sensors/frozen_frame_gate.hpp"

namespace wheelchair_nav {

class ObstacleViewGate {
 public:
  /// `future_tolerance`: s a cloud may be stamped ahead of the clock (stamp_freshness.hpp).
  ObstacleViewGate(const ObstacleStopConfig& config, int stride, double future_tolerance)
      : config_(config), stride_(stride), future_tolerance_(future_tolerance) {}
  /// "" when `points` (the finite points stridedFinitePoints sampled of `msg`) are a view at
  /// `now` (s), else why not: stamped ahead (it would count as fresh once the clock caught up
  /// with it, however long the camera has been dead by then), too few valid points
  /// (obstacleViewProblem), or the previous frame again.
  std::string problem(const sensor_msgs::PointCloud2& msg, const std::vector<Eigen::Vector3f>& points, double now);

 private:
  ObstacleStopConfig config_;
  int stride_;
  double future_tolerance_;
  // The frozen-frame gate compares the sampled points (noise makes every real frame differ);
  // it asks a cloud whether the frame has any return: one point says yes.
  FrozenFrameGate frozen_;
  pcl::PointCloud<pcl::PointXYZ> a_return_{1, 1, pcl::PointXYZ(0.0f, 0.0f, 1.0f)}, no_return_;
};

}  // namespace wheelchair_nav
