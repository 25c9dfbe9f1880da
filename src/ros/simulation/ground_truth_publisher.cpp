#include "wheelchair_nav/ros/simulation/ground_truth_publisher.hpp"

#include <nav_msgs/Odometry.h>
#include <tf2/LinearMath/Quaternion.h>

namespace wheelchair_nav {

GroundTruthPublisher::GroundTruthPublisher(ros::NodeHandle& nh, const SimulatorConfig& config)
    : config_(config), rng_(config.seed * 7919 + 13) {
  pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 50);
}

void GroundTruthPublisher::publish(const ros::Time& stamp, const Pose2D& pose, double linear, double angular) {
  std::normal_distribution<double> normal(0.0, 1.0);
  auto msg = boost::make_shared<nav_msgs::Odometry>();
  msg->header.stamp = stamp;
  msg->header.frame_id = config_.mocap_frame;
  msg->child_frame_id = config_.mocap_body_frame;
  msg->pose.pose.position.x = pose.x + config_.mocap_position_noise * normal(rng_);
  msg->pose.pose.position.y = pose.y + config_.mocap_position_noise * normal(rng_);
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, pose.yaw + config_.mocap_yaw_noise * normal(rng_));
  msg->pose.pose.orientation.x = q.x();
  msg->pose.pose.orientation.y = q.y();
  msg->pose.pose.orientation.z = q.z();
  msg->pose.pose.orientation.w = q.w();
  const double pos_var = config_.mocap_position_noise * config_.mocap_position_noise;
  msg->pose.covariance[0] = msg->pose.covariance[7] = msg->pose.covariance[14] = pos_var;
  msg->pose.covariance[21] = msg->pose.covariance[28] = msg->pose.covariance[35] =
      config_.mocap_yaw_noise * config_.mocap_yaw_noise;
  msg->twist.twist.linear.x = linear;
  msg->twist.twist.angular.z = angular;
  pub_.publish(msg);
}

}  // namespace wheelchair_nav
