#pragma once
// The obstacle camera's cloud as the controller reads it: the distance to the nearest obstacle
// ahead of the footprint, or why the cloud is no view at all (malformed, not placed in tf, stamped
// ahead, blind, frozen: ObstacleViewGate). A cloud that is no view does not refresh the view.
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>

#include <limits>
#include <string>

#include "wheelchair_nav/control/base_controller_config.hpp"
#include "wheelchair_nav/ros/control/obstacle_view_gate.hpp"

namespace wheelchair_nav {

class ObstacleCloudReader {
 public:
  explicit ObstacleCloudReader(const BaseControllerNodeConfig& config);

  struct Reading {
    std::string refused;     ///< why the cloud is no view ("" when it is one)
    bool malformed = false;  ///< refused as bad input (cloudProblem), not as a blind view
    double distance = std::numeric_limits<double>::infinity();  ///< m ahead of the footprint
  };
  /// The cloud `msg` at `now` (s); its frame placed in base_frame by `buffer` (the latest, static).
  Reading read(const sensor_msgs::PointCloud2& msg, const tf2_ros::Buffer& buffer, double now);

 private:
  std::string base_frame_;
  int stride_;
  ObstacleStopConfig obstacle_;
  ObstacleViewGate gate_;
};

}  // namespace wheelchair_nav
