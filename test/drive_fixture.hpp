#pragma once
// What a rostest that drives the chair through `waypoints` watches: the motion-capture truth and
// the controller's state. One set-up for the tests that drive, inject a fault and watch the stop.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <cmath>
#include <string>

#include "latest_message.hpp"
#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {
namespace testing_utils {

/// A path in odom of one waypoint at (x, y), stamped now: each call is a new goal.
inline nav_msgs::Path waypointPath(double x, double y = 0.0) {
  nav_msgs::Path path;
  path.header.frame_id = "odom";
  path.header.stamp = ros::Time::now();
  geometry_msgs::PoseStamped wp;
  wp.header = path.header;
  wp.pose.position.x = x;
  wp.pose.position.y = y;
  path.poses.push_back(wp);
  return path;
}

/// Switches a simulator fault (a std_srvs/SetBool service) on or off; false if the call failed.
inline bool setFault(ros::ServiceClient& fault, bool on) {
  std_srvs::SetBool request;
  request.request.data = on;
  return fault.call(request);
}

class DriveWatch {
 public:
  explicit DriveWatch(ros::NodeHandle& nh)
      : truth(nh, "ground_truth"),
        state(nh, "controller_state"),
        goal_pub_(nh.advertise<nav_msgs::Path>("waypoints", 1, true)) {}

  /// |linear.x| + |angular.z| by the truth: turning on the spot is motion too.
  double speed() const {
    const nav_msgs::Odometry t = truth.last();
    return std::abs(t.twist.twist.linear.x) + std::abs(t.twist.twist.angular.z);
  }

  /// Both the truth and the controller's state have arrived.
  bool heard() const { return truth.received() && state.received(); }

  /// The controller's phase and reason, for failure messages: "stopped 'stale pose'".
  std::string controller() const {
    const ControllerState s = state.last();
    return s.phase + " '" + s.reason + "'";
  }

  /// A new goal: one waypoint at (x, y) in odom.
  void sendGoal(double x, double y = 0.0) { goal_pub_.publish(waypointPath(x, y)); }

  LatestMessage<nav_msgs::Odometry> truth;
  LatestMessage<ControllerState> state;

 private:
  ros::Publisher goal_pub_;
};

}  // namespace testing_utils
}  // namespace wheelchair_nav
