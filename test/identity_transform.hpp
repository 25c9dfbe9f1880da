#pragma once
// A transform that only names two frames (parent -> child, no offset): the gtests that fill a
// tf2_ros::Buffer by hand, with no master.
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>

#include <string>

namespace wheelchair_nav {
namespace testing_tf {

inline geometry_msgs::TransformStamped identityTransform(const std::string& parent, const std::string& child,
                                                         const ros::Time& stamp = ros::Time()) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.rotation.w = 1.0;
  return t;
}

}  // namespace testing_tf
}  // namespace wheelchair_nav
