// Encoder odometry (paper section III-A): WheelEncoders -> nav_msgs/Odometry on `odom` and
// tf odom -> base_link, stamped with the encoder reading's stamp. With `input: joint_states`
// it reads the two wheel joints' positions (rad) from sensor_msgs/JointState instead (a
// ros_control robot), quantised to ticks_per_revolution so the same checks apply.
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "wheelchair_nav/WheelEncoders.h"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/time_jump_gate.hpp"
#include "wheelchair_nav/common/stamp_freshness.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/localization/wheel_joints.hpp"

namespace wheelchair_nav {

class EncoderOdometryNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "encoder_odometry", [](const ParamReader& p) {
      return readEncoderOdometryNodeConfig(p, packageDirectory() + "/config/chairs/paper.yaml");
    });
    odometry_ = std::make_unique<EncoderOdometry>(config_.odometry);
    time_jump_gate_ = TimeJumpGate(config_.odometry.max_reorder_s);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 50);
    // Before the subscription: its callback ticks the rate check.
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    encoder_rate_ = &diagnostics_->addRate("wheel_encoders rate", 0.5 * config_.expected_rate, 2.0 * config_.expected_rate);
    diagnostics_->add("encoder odometry", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
    if (config_.joint_states)
      encoder_sub_ = callbacks_.subscribe(nh, "joint_states", 100, &EncoderOdometryNodelet::onJointStates, this);
    else
      encoder_sub_ = callbacks_.subscribe(nh, "wheel_encoders", 100, &EncoderOdometryNodelet::onEncoders, this);
    stall_timer_ = callbacks_.timer(nh, "stall check", ros::Duration(config_.stall_timeout), &EncoderOdometryNodelet::checkStall, this);
    NODELET_INFO("encoder_odometry: chair '%s' (%s): wheel radius %.4f m, wheelbase %.4f m, %d-bit counters, "
                 "ticks per revolution %s, %s -> %s", config_.chair.name.c_str(), config_.chair_file.c_str(),
                 config_.odometry.wheel_radius_m, config_.odometry.wheelbase_m, config_.odometry.counter_bits,
                 config_.ticks_per_revolution > 0 ? std::to_string(config_.ticks_per_revolution).c_str() : "from each message",
                 config_.odom_frame.c_str(), config_.base_frame.c_str());
    NODELET_INFO("encoder_odometry: calibration %s", config_.chair.calibrationSummary().c_str());
  }

  void onEncoders(const WheelEncoders::ConstPtr& msg) {
    if (config_.ticks_per_revolution > 0 && msg->ticks_per_revolution != 0 &&
        msg->ticks_per_revolution != static_cast<uint32_t>(config_.ticks_per_revolution))
      NODELET_WARN_ONCE("encoder_odometry: the readings say %u ticks per revolution, the chair profile %d: using the "
                        "profile's (set it to 0 to take each message's)", msg->ticks_per_revolution,
                        config_.ticks_per_revolution);
    const uint32_t tpr = config_.ticks_per_revolution > 0 ? config_.ticks_per_revolution : msg->ticks_per_revolution;
    if (tpr == 0) {
      NODELET_ERROR_THROTTLE(5.0, "encoder_odometry: ticks_per_revolution is 0 in the message and not set as a parameter; ignoring readings");
      return;
    }
    integrate(msg->header.stamp, msg->left_ticks, msg->right_ticks, tpr);
  }

  void onJointStates(const sensor_msgs::JointState::ConstPtr& msg) {
    const WheelJointPositions wheels = wheelJointPositions(*msg, config_.left_wheel_joint, config_.right_wheel_joint);
    if (!wheels.left || !wheels.right) {
      // Other joints (an arm) may come in their own messages: only warn when nothing matches.
      if (wheels.left || wheels.right)
        NODELET_WARN_THROTTLE(5.0, "encoder_odometry: joint_states has only one of %s, %s (or a non-finite position)",
                              config_.left_wheel_joint.c_str(), config_.right_wheel_joint.c_str());
      return;
    }
    const auto tpr = static_cast<uint32_t>(config_.ticks_per_revolution);
    integrate(msg->header.stamp, wheelAngleToTicks(*wheels.left, tpr), wheelAngleToTicks(*wheels.right, tpr), tpr);
  }

  // A lone reading stamped well before the last one is dropped; a jump back goes to the
  // odometry (and resets it) only once readings go on from it (TimeJumpGate).
  void integrate(const ros::Time& stamp, int64_t left_ticks, int64_t right_ticks, uint32_t tpr) {
    encoder_rate_->tick();
    std::lock_guard<std::mutex> lock(mutex_);  // the diagnostics read the state from the timer
    const ros::Time clock = ros::Time::now();
    // No clock yet (sim time before the first /clock): nothing to compare with.
    if (!clock.isZero() && stampedAhead(clock.toSec(), stamp.toSec(), config_.future_tolerance)) {
      ++future_readings_;
      NODELET_ERROR_THROTTLE(2.0, "encoder_odometry: reading stamped %.3f s ahead of the clock refused (the encoder "
                             "driver's clock is off?); its ticks come with the next good reading",
                             (stamp - clock).toSec());
      return;
    }
    const std::vector<GatedEncoderReading> now =
        time_jump_gate_.admit({stamp.toSec(), static_cast<int64_t>(stamp.toNSec()), left_ticks, right_ticks, tpr},
                              odometry_->lastStamp());
    if (now.empty())
      NODELET_WARN_THROTTLE(2.0, "encoder_odometry: reading %.3f s older than the last one held: dropped unless "
                            "the next readings go on from it (a jump back in time)", odometry_->lastStamp() - stamp.toSec());
    for (const GatedEncoderReading& r : now) integrateOne(ros::Time().fromNSec(r.stamp_ns), r.left, r.right, r.ticks_per_revolution);
  }

  void integrateOne(const ros::Time& stamp, int64_t left_ticks, int64_t right_ticks, uint32_t tpr) {
    const double t = stamp.toSec();
    const double previous_t = odometry_->lastStamp();
    const EncoderUpdate result = odometry_->update(t, left_ticks, right_ticks, tpr);
    last_reading_ = stamp;
    stalled_ = false;
    ++counts_[static_cast<size_t>(result)];
    switch (result) {
      case EncoderUpdate::kTimeJumpedBack:
        NODELET_WARN("encoder_odometry: time jumped back by %.3f s (a looping bag?): odometry reset to the origin",
                     previous_t - t);
        break;
      case EncoderUpdate::kRejectedGlitch:
        NODELET_WARN_THROTTLE(1.0, "encoder_odometry: implausible encoder jump (left %lld, right %lld ticks) rejected",
                              static_cast<long long>(left_ticks), static_cast<long long>(right_ticks));
        return;
      case EncoderUpdate::kRebaselined:
        NODELET_WARN("encoder_odometry: encoder counters jumped and stayed there: taking them as the new reference");
        return;
      case EncoderUpdate::kDuplicateStamp:
        NODELET_WARN_THROTTLE(5.0, "encoder_odometry: reading with a repeated stamp %.3f ignored", t);
        return;
      case EncoderUpdate::kOutOfOrder:
        NODELET_WARN_THROTTLE(2.0, "encoder_odometry: reading out of order (%.3f s older than the last one) ignored",
                              previous_t - t);
        return;
      case EncoderUpdate::kInitialized:
      case EncoderUpdate::kUpdated:
        break;
    }
    if (const std::string wheel = odometry_->stuckWheel(); !wheel.empty()) {
      ++stuck_wheel_readings_;
      NODELET_WARN_THROTTLE(2.0, "encoder_odometry: the %s wheel's counter has not moved while the other wheel rolled "
                            "%.2f m: a stuck counter (or a turn about that wheel)", wheel.c_str(),
                            odometry_->stuckWheelTravel());
    }
    publish(stamp);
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
    std::lock_guard<std::mutex> lock(mutex_);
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

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double age = last_reading_.isZero() ? -1.0 : (ros::Time::now() - last_reading_).toSec();
    if (last_reading_.isZero()) s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no wheel_encoders yet");
    else if (stalled_) s.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "wheel_encoders stalled (%.1f s)", age);
    else if (const std::string wheel = odometry_->stuckWheel(); !wheel.empty())
      s.summary(diagnostic_msgs::DiagnosticStatus::WARN, wheel + " wheel counter static while the other wheel rolls (stuck?)");
    else if (future_readings_ > reported_future_)
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "readings stamped ahead of the clock refused");
    else if (const char* problem = newProblem())
      s.summary(diagnostic_msgs::DiagnosticStatus::WARN, problem);
    else s.summary(diagnostic_msgs::DiagnosticStatus::OK, "integrating");
    reported_ = counts_;
    reported_future_ = future_readings_;
    s.add("last reading age [s]", age);
    s.add("readings", count(EncoderUpdate::kUpdated));
    s.add("glitches rejected", count(EncoderUpdate::kRejectedGlitch));
    s.add("counters re-baselined", count(EncoderUpdate::kRebaselined));
    s.add("repeated stamps", count(EncoderUpdate::kDuplicateStamp));
    s.add("time jumps back (resets)", count(EncoderUpdate::kTimeJumpedBack));
    s.add("readings out of order", count(EncoderUpdate::kOutOfOrder));
    s.add("late readings dropped (no jump back)", time_jump_gate_.dropped());
    s.add("readings stamped ahead of the clock refused", future_readings_);
    s.add("readings with a wheel counter static (stuck?)", stuck_wheel_readings_);
    const Pose2D& pose = odometry_->pose();
    s.addf("pose (x, y, yaw)", "%.3f m, %.3f m, %.1f deg", pose.x, pose.y, pose.yaw * 180.0 / M_PI);
  }
  size_t count(EncoderUpdate u) const { return counts_[static_cast<size_t>(u)]; }
  /// What went wrong with the readings since the last diagnostics report, or nullptr.
  const char* newProblem() const {
    const std::pair<EncoderUpdate, const char*> problems[] = {
        {EncoderUpdate::kRejectedGlitch, "implausible encoder jumps rejected"},
        {EncoderUpdate::kRebaselined, "encoder counters jumped and stayed: re-baselined"},
        {EncoderUpdate::kTimeJumpedBack, "time jumped back: odometry reset to the origin"},
        {EncoderUpdate::kOutOfOrder, "readings out of order ignored"},
        {EncoderUpdate::kDuplicateStamp, "readings with a repeated stamp ignored"},
    };
    for (const auto& [update, what] : problems)
      if (count(update) > reported_[static_cast<size_t>(update)]) return what;
    return nullptr;
  }

  EncoderOdometryNodeConfig config_;
  CallbackGuard callbacks_{"encoder_odometry"};
  std::mutex mutex_;
  std::unique_ptr<EncoderOdometry> odometry_;
  TimeJumpGate time_jump_gate_{0.0};  // set in onInit, from config_.odometry.max_reorder_s
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
  ros::Publisher odom_pub_;
  ros::Subscriber encoder_sub_;
  ros::Timer stall_timer_;
  ros::Time last_reading_;
  bool stalled_ = false;
  std::array<size_t, 8> counts_{};  // per EncoderUpdate value
  std::array<size_t, 8> reported_{};  // counts_ at the last diagnostics report
  size_t stuck_wheel_readings_ = 0;
  size_t future_readings_ = 0, reported_future_ = 0;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
  diagnostic_updater::FrequencyStatus* encoder_rate_ = nullptr;  // owned by diagnostics_
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::EncoderOdometryNodelet, nodelet::Nodelet)
