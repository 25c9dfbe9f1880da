#include "wheelchair_nav/ros/control/obstacle_cloud_reader.hpp"

#include <vector>

#include "wheelchair_nav/ros/common/transform_conversions.hpp"
#include "wheelchair_nav/ros/sensors/cloud_points.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"

namespace wheelchair_nav {

ObstacleCloudReader::ObstacleCloudReader(const BaseControllerNodeConfig& config)
    : base_frame_(config.base_frame),
      stride_(config.obstacle_stride),
      obstacle_(config.obstacle),
      gate_(config.obstacle, config.obstacle_stride, config.safety.future_tolerance) {}

ObstacleCloudReader::Reading ObstacleCloudReader::read(const sensor_msgs::PointCloud2& msg,
                                                       const tf2_ros::Buffer& buffer, double now) {
  Reading r;
  if (const std::string problem = cloudProblem(msg); !problem.empty()) {
    r.refused = "malformed: " + problem;
    r.malformed = true;
    return r;
  }
  Eigen::Isometry3f T_base_cloud;
  try {  // the extrinsic: static
    T_base_cloud = toIsometry(buffer.lookupTransform(base_frame_, msg.header.frame_id, ros::Time(0)).transform).cast<float>();
  } catch (const tf2::TransformException& e) {
    r.refused = std::string("not placed: ") + e.what();
    return r;
  }
  const std::vector<Eigen::Vector3f> points = stridedFinitePoints(msg, stride_, T_base_cloud);
  r.refused = gate_.problem(msg, points, now);
  if (r.refused.empty()) r.distance = obstacleDistanceAhead(points, obstacle_);
  return r;
}

}  // namespace wheelchair_nav
