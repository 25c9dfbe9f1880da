// Encoder odometry (paper section III-A): WheelEncoders -> nav_msgs/Odometry on `odom` and
// tf odom -> base_link, stamped with the encoder reading's stamp.
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/core/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/ros/param_reader.hpp"

namespace wheelchair_nav {

struct EncoderOdometryNodeConfig {
  EncoderOdometryConfig odometry;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool publish_tf = true;
  double stall_timeout = 0.5;  // s without readings before warning that the stream stalled
  int ticks_per_revolution = 0;  // 0: trust the message's field
};

class EncoderOdometryNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "encoder_odometry", &readConfig);
    odometry_ = std::make_unique<EncoderOdometry>(config_.odometry);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 50);
    encoder_sub_ = nh.subscribe("wheel_encoders", 100, &EncoderOdometryNodelet::onEncoders, this);
    stall_timer_ = nh.createTimer(ros::Duration(config_.stall_timeout), &EncoderOdometryNodelet::checkStall, this);
    NODELET_INFO("encoder_odometry: wheel radius %.4f m, wheelbase %.4f m, %d-bit counters, %s -> %s",
                 config_.odometry.wheel_radius_m, config_.odometry.wheelbase_m, config_.odometry.counter_bits,
                 config_.odom_frame.c_str(), config_.base_frame.c_str());
  }

  static EncoderOdometryNodeConfig readConfig(const ParamReader& p) {
    EncoderOdometryNodeConfig c;
    c.odometry = readEncoderOdometryConfig(p);
    c.odom_frame = p.nonEmpty("odom_frame", c.odom_frame);
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    ParamReader::requireUniqueFrames({{"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
    c.publish_tf = p.get("publish_tf", c.publish_tf);
    c.stall_timeout = p.positive("stall_timeout", c.stall_timeout);
    c.ticks_per_revolution = p.get("ticks_per_revolution", 0);
    if (c.ticks_per_revolution < 0) p.fail("ticks_per_revolution", "must be >= 0 (0: from the message)");
    return c;
  }

  void onEncoders(const WheelEncoders::ConstPtr& msg) {
    const uint32_t tpr = config_.ticks_per_revolution > 0 ? config_.ticks_per_revolution : msg->ticks_per_revolution;
    if (tpr == 0) {
      NODELET_ERROR_THROTTLE(5.0, "encoder_odometry: ticks_per_revolution is 0 in the message and not set as a parameter; ignoring readings");
      return;
    }
    const double t = msg->header.stamp.toSec();
    const double previous_t = odometry_->lastStamp();
    const EncoderUpdate result = odometry_->update(t, msg->left_ticks, msg->right_ticks, tpr);
    last_reading_ = msg->header.stamp;
    stalled_ = false;
    switch (result) {
      case EncoderUpdate::kTimeJumpedBack:
        NODELET_WARN("encoder_odometry: time jumped back by %.3f s (a looping bag?): odometry reset to the origin",
                     previous_t - t);
        break;
      case EncoderUpdate::kRejectedGlitch:
        NODELET_WARN_THROTTLE(1.0, "encoder_odometry: implausible encoder jump (left %d, right %d ticks) rejected",
                              msg->left_ticks, msg->right_ticks);
        return;
      case EncoderUpdate::kRebaselined:
        NODELET_WARN("encoder_odometry: encoder counters jumped and stayed there: taking them as the new reference");
        return;
      case EncoderUpdate::kDuplicateStamp:
        NODELET_WARN_THROTTLE(5.0, "encoder_odometry: reading with a repeated stamp %.3f ignored", t);
        return;
      case EncoderUpdate::kInitialized:
      case EncoderUpdate::kUpdated:
        break;
    }
    publish(msg->header.stamp);
  }

  void publish(const ros::Time& stamp) {
    const Pose2D& pose = odometry_->pose();
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, pose.yaw);

    auto odom = boost::make_shared<nav_msgs::Odometry>();
    odom->header.stamp = stamp;
    odom->header.frame_id = config_.odom_frame;
    odom->child_frame_id = config_.base_frame;
    odom->pose.pose.position.x = pose.x;
    odom->pose.pose.position.y = pose.y;
    odom->pose.pose.orientation.x = q.x();
    odom->pose.pose.orientation.y = q.y();
    odom->pose.pose.orientation.z = q.z();
    odom->pose.pose.orientation.w = q.w();
    // 6x6 row-major (x, y, z, roll, pitch, yaw); planar motion: z/roll/pitch are not observed.
    const Eigen::Matrix3d& P = odometry_->covariance();
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) odom->pose.covariance[idx[r] * 6 + idx[c]] = P(r, c);
    odom->pose.covariance[2 * 6 + 2] = odom->pose.covariance[3 * 6 + 3] = odom->pose.covariance[4 * 6 + 4] = 1e6;
    odom->twist.twist.linear.x = odometry_->linearVelocity();
    odom->twist.twist.angular.z = odometry_->angularVelocity();
    odom->twist.covariance[0] = odom->twist.covariance[35] = 1e-3;
    odom->twist.covariance[7] = odom->twist.covariance[14] = odom->twist.covariance[21] =
        odom->twist.covariance[28] = 1e6;
    odom_pub_.publish(odom);

    if (!config_.publish_tf) return;
    if (!broadcaster_) broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    geometry_msgs::TransformStamped tf;
    tf.header = odom->header;
    tf.child_frame_id = config_.base_frame;
    tf.transform.translation.x = pose.x;
    tf.transform.translation.y = pose.y;
    tf.transform.rotation = odom->pose.pose.orientation;
    broadcaster_->sendTransform(tf);
  }

  void checkStall(const ros::TimerEvent&) {
    if (last_reading_.isZero()) {
      NODELET_WARN_THROTTLE(10.0, "encoder_odometry: no wheel_encoders received yet");
      return;
    }
    const double age = (ros::Time::now() - last_reading_).toSec();
    if (age > config_.stall_timeout && !stalled_) {
      stalled_ = true;
      NODELET_WARN("encoder_odometry: wheel_encoders stalled (last reading %.2f s ago); odom -> %s is no longer updated",
                   age, config_.base_frame.c_str());
    }
  }

  EncoderOdometryNodeConfig config_;
  std::unique_ptr<EncoderOdometry> odometry_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
  ros::Publisher odom_pub_;
  ros::Subscriber encoder_sub_;
  ros::Timer stall_timer_;
  ros::Time last_reading_;
  bool stalled_ = false;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::EncoderOdometryNodelet, nodelet::Nodelet)
