// The paper's offline experiment (section V-A): drive N square loops of a given side, CW or
// CCW, through the base controller, then ask the evaluator for the figures and exit (so a
// launch file with this node `required` ends when the experiment does).
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <atomic>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "wheelchair_nav/ControllerState.h"
#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/ros/common/driver_node.hpp"

namespace wheelchair_nav {

/// Corners of `loops` squares of `side` m starting at `start` and going first straight ahead;
/// counter-clockwise turns left (+y first), clockwise right.
std::vector<Pose2D> squareCorners(const Pose2D& start, double side, int loops, bool clockwise) {
  const double s = clockwise ? -1.0 : 1.0;
  const Pose2D local[4] = {{side, 0, 0}, {side, s * side, 0}, {0, s * side, 0}, {0, 0, 0}};
  std::vector<Pose2D> corners;
  for (int l = 0; l < loops; ++l)
    for (const Pose2D& c : local) corners.push_back(start * c);
  return corners;
}

class SquareDriver {
 public:
  SquareDriver() : pnh_("~"), listener_(buffer_) {
    pnh_.param("loops", loops_, 1);
    pnh_.param("side", side_, 2.0);
    std::string direction;
    pnh_.param<std::string>("direction", direction, "ccw");
    pnh_.param<std::string>("pose_frame", pose_frame_, "odom");
    pnh_.param<std::string>("base_frame", base_frame_, "base_link");
    pnh_.param("settle_time", settle_time_, 2.0);
    pnh_.param("timeout", timeout_, 600.0);
    pnh_.param<std::vector<std::string>>("finish_services", finish_services_, {"evaluator/finish"});
    if (loops_ < 1 || loops_ > 1000) fatal("loops must be in [1, 1000]");
    if (!(side_ > 0.1 && side_ < 50.0)) fatal("side must be in (0.1, 50) m");
    if (direction != "cw" && direction != "ccw") fatal("direction must be cw or ccw, got '" + direction + "'");
    clockwise_ = direction == "cw";
    path_pub_ = nh_.advertise<nav_msgs::Path>("waypoints", 1, true);
    state_sub_ = nh_.subscribe("controller_state", 10, &SquareDriver::onState, this);
  }

  int run() {
    const ros::Time deadline_wall_start = ros::Time::now();
    ROS_INFO("square_driver: waiting for the pose %s -> %s", pose_frame_.c_str(), base_frame_.c_str());
    geometry_msgs::TransformStamped start_tf;
    while (ros::ok()) {
      try {
        start_tf = buffer_.lookupTransform(pose_frame_, base_frame_, ros::Time(0));
        break;
      } catch (const tf2::TransformException&) {
        ros::Duration(0.05).sleep();
      }
    }
    while (ros::ok() && path_pub_.getNumSubscribers() == 0) ros::Duration(0.05).sleep();
    ros::Duration(0.5).sleep();  // let the evaluator and the controller see the chair at rest
    const Pose2D start{start_tf.transform.translation.x, start_tf.transform.translation.y,
                       tf2::getYaw(start_tf.transform.rotation)};

    nav_msgs::Path path;
    path.header.stamp = ros::Time::now();
    path.header.frame_id = pose_frame_;
    for (const Pose2D& c : squareCorners(start, side_, loops_, clockwise_)) {
      geometry_msgs::PoseStamped p;
      p.header = path.header;
      p.pose.position.x = c.x;
      p.pose.position.y = c.y;
      p.pose.orientation.w = 0.0;  // all-zero quaternion: no heading goal here
      path.poses.push_back(p);
    }
    tf2::Quaternion q;  // back to the start heading at the very end: 360 deg a loop
    q.setRPY(0, 0, start.yaw);
    path.poses.back().pose.orientation.x = q.x();
    path.poses.back().pose.orientation.y = q.y();
    path.poses.back().pose.orientation.z = q.z();
    path.poses.back().pose.orientation.w = q.w();
    path_pub_.publish(path);
    ROS_INFO("square_driver: %d %s loop(s) of %.2f m sent", loops_, clockwise_ ? "CW" : "CCW", side_);

    while (ros::ok() && !done_) {
      if ((ros::Time::now() - deadline_wall_start).toSec() > timeout_) {
        ROS_ERROR("square_driver: timed out after %.0f s of sim time", timeout_);
        return 1;
      }
      ros::Duration(0.05).sleep();
    }
    ros::Duration(settle_time_).sleep();  // the chair coasts a little after the last command

    // Every recorder that wants the run (the evaluator, a calibrator) is asked to finish it.
    std::string summary;
    for (const std::string& service : finish_services_) {
      ros::ServiceClient finish = nh_.serviceClient<std_srvs::Trigger>(service);
      if (!finish.waitForExistence(ros::Duration(10.0))) {
        ROS_ERROR("square_driver: service %s not available", service.c_str());
        return 1;
      }
      std_srvs::Trigger call;
      if (!finish.call(call) || !call.response.success) {
        ROS_ERROR("square_driver: %s failed: %s", service.c_str(), call.response.message.c_str());
        return 1;
      }
      summary += call.response.message + " ";
    }
    ROS_INFO("square_driver: done. %s", summary.c_str());
    return 0;
  }

 private:
  void onState(const ControllerState::ConstPtr& s) {
    if (s->goal_id >= 1 && s->phase == "done") done_ = true;
  }
  [[noreturn]] void fatal(const std::string& why) {
    ROS_FATAL("square_driver: parameter %s", why.c_str());
    throw std::invalid_argument(why);
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher path_pub_;
  ros::Subscriber state_sub_;
  int loops_ = 1;
  double side_ = 2.0, settle_time_ = 2.0, timeout_ = 600.0;
  bool clockwise_ = false;
  std::string pose_frame_, base_frame_;
  std::vector<std::string> finish_services_;
  std::atomic<bool> done_{false};
};

}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  return wheelchair_nav::runDriverNode<wheelchair_nav::SquareDriver>(argc, argv, "square_driver", 1);
}
