// Rotate-then-translate base controller (paper IV-A / IV-B) closed on a pose read from tf:
// `pose_frame` -> `base_frame`, i.e. odom (encoder-only scheme) or map (ICP-updated scheme).
// Safety (SafetySupervisor): no pose, or a pose older than `pose_timeout`, stops the chair at
// once. With `obstacle_points` set (the obstacle Kinect's cloud), forward motion also stops when
// something is inside `stop_distance` ahead of the footprint (held until a new goal: the planner
// replans around it), and while that cloud is older than `obstacle_timeout`.
//
// Threads: every callback here (control timer, clock watch, waypoints, obstacle cloud,
// diagnostics, dynamic_reconfigure) is on the nodelet's single-threaded queue (getNodeHandle()
// and getPrivateNodeHandle() share it), so they never run at once and need no lock. onInit runs
// on the manager's thread: it builds the controller and the supervisor and publishes the first
// state before it creates the timers and subscriptions that use them. tf2's Buffer has its own.
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>

#include <cmath>
#include <memory>
#include <optional>

#include "wheelchair_nav/control/base_controller_config_reader.hpp"
#include "wheelchair_nav/control/safety_supervisor.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/static_transform_keeper.hpp"
#include "wheelchair_nav/ros/control/controller_reconfigure.hpp"
#include "wheelchair_nav/ros/control/controller_status.hpp"
#include "wheelchair_nav/ros/control/obstacle_cloud_reader.hpp"
#include "wheelchair_nav/ros/control/path_guard.hpp"

namespace wheelchair_nav {

class BaseControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    config_ = readConfigOrFail(pnh, "base_controller", [](const ParamReader& p) {
      BaseControllerNodeConfig c = readBaseControllerConfig(p, packageDirectory());
      for (const auto& l : c.ignored_limits)
        ROS_WARN("base_controller: parameter '%s' = %g ignored at start-up: the limit is the chair profile's (%g, %s)",
                 p.handle().resolveName(l.name).c_str(), l.given, l.used, c.chair_file.c_str());
      return c;
    });
    setReconfigureLimits(pnh, config_.control);
    NODELET_INFO("base_controller: chair '%s' (%s): limits %.2f m/s, %.2f rad/s, %.2f m/s^2, %.2f rad/s^2",
                 config_.chair_name.c_str(), config_.chair_file.c_str(), config_.control.max_linear_velocity,
                 config_.control.max_angular_velocity, config_.control.max_linear_acceleration,
                 config_.control.max_angular_acceleration);
    controller_ = std::make_unique<RotateTranslateController>(config_.control);
    safety_ = std::make_unique<SafetySupervisor>(config_.safety);
    const RotateTranslateConfig& k = config_.control;
    const PoseJumpLimits jump_limits{k.max_linear_velocity, k.max_angular_velocity, k.max_linear_acceleration,
                                     k.max_angular_acceleration, config_.safety.pose_timeout};
    path_guard_ = std::make_unique<PathGuard>(config_.path_age, PoseJumpDetector(config_.pose_jump, jump_limits),
                                              config_.pose_frame, ros::Time::now());
    obstacle_reader_ = std::make_unique<ObstacleCloudReader>(config_);
    tf_ = std::make_unique<TfListening>(nh);
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    status_ = std::make_unique<ControllerStatus>(nh, config_.pose_frame + " -> " + config_.base_frame,
                                                 !config_.obstacle_points.empty());
    publishState(ros::Time::now());
    // Live tuning: the server starts from the loaded parameters (same names) and calls back once.
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<BaseControllerConfig>>(pnh);
    reconfigure_->setCallback(callbacks_.wrap("reconfigure", [this](BaseControllerConfig& c, uint32_t) { onReconfigure(c); }));
    static_keeper_ = std::make_unique<StaticTransformKeeper>(nh, tf_->buffer);
    goal_sub_ = callbacks_.subscribe(nh, "waypoints", 2, &BaseControllerNodelet::onWaypoints, this);
    if (!config_.obstacle_points.empty())
      obstacle_sub_ = callbacks_.subscribe(nh, config_.obstacle_points, 1, &BaseControllerNodelet::onObstacleCloud, this);
    // A control step that threw sends a stop: the last command must not stand, nor come back
    // at the next good tick (the controller's ramp starts from zero again).
    timer_ = callbacks_.timer(nh, "control", ros::Duration(1.0 / config_.control_rate), &BaseControllerNodelet::onTimer, this,
                              [this] {
                                stopNow();
                                last_update_ = ros::Time();
                              });
    // With sim time (a simulator, a bag) the control timer stops when the clock does, and the
    // last command would stand: a wall-clock watch sends the stop itself.
    if (ros::Time::isSimTime())
      clock_watch_ = callbacks_.wallTimer(nh, "clock watch", ros::WallDuration(0.1), &BaseControllerNodelet::onClockWatch, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, pnh, getName());
    diagnostics_->add("base controller", [this](diagnostic_updater::DiagnosticStatusWrapper& s) {
      status_->diagnose(s, *safety_, goal_, ros::Time::now().toSec());
    });
    callbacks_.addTo(*diagnostics_);
    NODELET_INFO("base_controller: pose from %s -> %s at %.0f Hz, stops on pose older than %.2f s",
                 config_.pose_frame.c_str(), config_.base_frame.c_str(), config_.control_rate,
                 config_.safety.pose_timeout);
  }

  // Live tuning stays within the chair: limits clamped to the profile's, stop_distance checked.
  void onReconfigure(BaseControllerConfig& c) {
    const ReconfigureOutcome r = reconfiguredWithinChair(controller_->config(), c, config_);
    if (!r.clamped.empty())
      NODELET_WARN_THROTTLE(5.0, "base_controller: reconfigured limits clamped to the chair profile's (%s): %s",
                            config_.chair_file.c_str(), describe(r.clamped).c_str());
    if (const RotateTranslateConfig& k = r.config; r.refused.empty()) {
      controller_->setConfig(k);
      NODELET_INFO("base_controller: limits %.2f m/s, %.2f rad/s; gains %.2f / %.2f / %.2f", k.max_linear_velocity,
                   k.max_angular_velocity, k.rotation_gain, k.translation_gain, k.heading_correction_gain);
    } else {
      NODELET_ERROR_THROTTLE(5.0, "base_controller: reconfigure refused (%s); the previous limits and gains stay",
                             r.refused.c_str());
    }
    reportInForce(c, controller_->config());
  }

  // A path refused (from before the start, too old, ahead: PathGuard; not convertible) or empty
  // stops the chair; an empty one while not driving (a finished goal's end) keeps the state.
  void onWaypoints(const nav_msgs::Path::ConstPtr& path) {
    ++goal_.count;
    goal_.path_stamp = path->header.stamp;  // the path's id, in controller_state
    const ros::Time now = ros::Time::now();
    watchClock(now);
    std::string refused;
    std::vector<Waypoint> waypoints = path_guard_->accept(*path, now, tf_->buffer, config_.transform_timeout, &refused);
    if (!refused.empty() || waypoints.empty()) {
      const ControllerPhase phase = controller_->phase();
      if (!refused.empty()) NODELET_ERROR_THROTTLE(1.0, "base_controller: goal %u: %s", goal_.count, refused.c_str());
      else NODELET_INFO("base_controller: goal %u is empty: stopping", goal_.count);
      if (!refused.empty() || (phase != ControllerPhase::kIdle && phase != ControllerPhase::kDone)) {
        controller_->cancel();
        goal_.reason = refused.empty() ? "cancelled" : refused;
      }
      stopNow();
      publishState(path->header.stamp);
      return;
    }
    controller_->setWaypoints(std::move(waypoints));
    safety_->newGoal();  // a new goal taken (not a refused or empty one): the planner has seen the obstacle
    path_guard_->driving(*path, tf_->buffer);
    goal_.reason.clear();
    last_update_ = ros::Time();
    NODELET_INFO("base_controller: goal %u with %zu waypoints", goal_.count, controller_->waypointCount());
    publishState(path->header.stamp);
  }

  void onObstacleCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    // A malformed, unplaced, future-stamped, blind or frozen cloud is no view: the last one ages
    // out, the obstacle camera goes stale and forward motion stops.
    const ObstacleCloudReader::Reading r = obstacle_reader_->read(*msg, tf_->buffer, ros::Time::now().toSec());
    if (r.refused.empty()) {
      safety_->observeObstacle(msg->header.stamp.toSec(), r.distance);
      return;
    }
    if (r.malformed) NODELET_ERROR_THROTTLE(5.0, "base_controller: obstacle cloud ignored: %s", r.refused.c_str());
    else NODELET_WARN_THROTTLE(2.0, "base_controller: obstacle cloud is no view: %s", r.refused.c_str());
    safety_->refuseObstacleView(r.refused);
  }

  void onTimer(const ros::TimerEvent& event) {
    const ros::Time now = event.current_real;
    watchClock(now);
    const ControllerPhase before = controller_->phase();
    const bool active = before != ControllerPhase::kIdle && before != ControllerPhase::kDone;

    geometry_msgs::TransformStamped pose_tf;
    std::optional<double> pose_stamp;
    try {
      pose_tf = tf_->buffer.lookupTransform(config_.pose_frame, config_.base_frame, ros::Time(0));
      pose_stamp = pose_tf.header.stamp.toSec();
    } catch (const tf2::TransformException& e) {
      if (active) NODELET_WARN_THROTTLE(1.0, "base_controller: no pose %s -> %s: %s", config_.pose_frame.c_str(),
                                        config_.base_frame.c_str(), e.what());
    }
    const Pose2D pose{pose_tf.transform.translation.x, pose_tf.transform.translation.y,
                      tf2::getYaw(pose_tf.transform.rotation)};
    const bool finite = std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
    const SafetyVerdict pose_verdict = safety_->checkPose(now.toSec(), pose_stamp, finite);
    const bool stale_changed = safety_->poseStaleChanged();
    if (!active) {
      if (stale_changed || now - status_->lastPublished() > ros::Duration(1.0)) publishState(now);
      return;
    }
    if (safety_->poseStale()) {
      NODELET_WARN_THROTTLE(1.0, "base_controller: pose %s -> %s: %s (%.2f s old): stopping", config_.pose_frame.c_str(),
                            config_.base_frame.c_str(), pose_verdict.reason.c_str(),
                            pose_tf.header.stamp.isZero() ? -1.0 : now.toSec() - pose_tf.header.stamp.toSec());
      goal_.reason = pose_verdict.reason;
      stopNow();
      last_update_ = ros::Time();
      if (stale_changed) publishState(now);
      return;
    }
    if (!pose_verdict.go()) {  // a non-finite pose
      NODELET_ERROR_THROTTLE(1.0, "base_controller: pose %s -> %s is not finite: stopping", config_.pose_frame.c_str(),
                             config_.base_frame.c_str());
      goal_.reason = pose_verdict.reason;
      stopNow();
      last_update_ = ros::Time();
      return;
    }
    // The pose, or the transform the path was converted with, jumped: held until a new path.
    const std::string& jump = path_guard_->check(pose, pose_tf.header.stamp, tf_->buffer);
    if (path_guard_->timeWentBack() > 0.0)
      NODELET_WARN_THROTTLE(1.0, "base_controller: the pose's stamp went back %.3f s (a bag loop, a simulator restart?): "
                            "a new reference unless it moved farther than the chair can unseen", path_guard_->timeWentBack());
    if (!jump.empty()) {
      NODELET_WARN_THROTTLE(1.0, "base_controller: %s: stopped until a new path", jump.c_str());
      const bool changed = goal_.reason != jump;
      goal_.reason = jump;
      stopNow();
      last_update_ = ros::Time();
      if (changed) publishState(now);
      return;
    }
    const std::string previous_reason = goal_.reason;
    goal_.reason.clear();
    const double dt = last_update_.isZero() ? 1.0 / config_.control_rate : (now - last_update_).toSec();
    last_update_ = now;
    const VelocityCommand cmd = controller_->update(pose, std::max(dt, 0.0));
    const SafetyVerdict forward = cmd.linear > 0.0 ? safety_->checkForward(now.toSec()) : SafetyVerdict{};
    if (!forward.go()) {
      // Turning in place stays allowed (the footprint is round); driving ahead does not.
      NODELET_WARN_THROTTLE(1.0, "base_controller: %s: stopping", forward.reason.c_str());
      goal_.reason = forward.reason;
      stopNow();
      last_update_ = ros::Time();
      if (previous_reason != forward.reason || stale_changed) publishState(now);
      return;
    }
    if (!previous_reason.empty() || stale_changed) publishState(now);  // resumed
    geometry_msgs::Twist twist;
    twist.linear.x = cmd.linear;
    twist.angular.z = cmd.angular;
    cmd_pub_.publish(twist);
    if (controller_->phase() != before || controller_->waypointIndex() != status_->lastWaypointIndex()) publishState(now);
  }

  void onClockWatch(const ros::WallTimerEvent&) {
    const ros::Time now = ros::Time::now();
    switch (safety_->watchClock(now.toSec(), ros::WallTime::now().toSec())) {
      case SafetySupervisor::ClockEvent::kPaused:
        cmd_pub_.publish(geometry_msgs::Twist());
        NODELET_WARN("base_controller: ROS time has stood still at %.3f for %.1f s (wall): the simulation or bag "
                     "paused? zero velocity sent; control resumes with the clock", now.toSec(),
                     config_.safety.clock_timeout);
        break;
      case SafetySupervisor::ClockEvent::kResumed:
        NODELET_WARN("base_controller: the clock runs again after standing still for %.1f s (wall)",
                     safety_->clockPause());
        break;
      case SafetySupervisor::ClockEvent::kNone:
        break;
    }
  }

  // Time went back (a bag loop, a simulator restart): paths are dated from now on.
  void watchClock(const ros::Time& now) {
    if (const std::string warning = path_guard_->watchClock(now); !warning.empty())
      NODELET_WARN("base_controller: %s", warning.c_str());
  }

  void stopNow() {
    controller_->stop();
    cmd_pub_.publish(geometry_msgs::Twist());
  }

  void publishState(const ros::Time& stamp) { status_->publish(stamp, *controller_, *safety_, goal_); }

  BaseControllerNodeConfig config_;
  CallbackGuard callbacks_{"base_controller"};
  std::unique_ptr<RotateTranslateController> controller_;
  std::unique_ptr<SafetySupervisor> safety_;
  std::unique_ptr<PathGuard> path_guard_;  // a new path's age; a pose jump while driving it
  std::unique_ptr<ObstacleCloudReader> obstacle_reader_;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  std::unique_ptr<StaticTransformKeeper> static_keeper_;
  ros::Publisher cmd_pub_;
  std::unique_ptr<ControllerStatus> status_;  // controller_state and the diagnostics
  ros::Subscriber goal_sub_, obstacle_sub_;
  ros::Timer timer_;
  ros::WallTimer clock_watch_;
  ros::Time last_update_;
  ControllerGoal goal_;  // the goal held, its id, why the chair is stopped
  std::unique_ptr<dynamic_reconfigure::Server<BaseControllerConfig>> reconfigure_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::BaseControllerNodelet, nodelet::Nodelet)
