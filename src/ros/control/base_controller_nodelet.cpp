// Rotate-then-translate base controller (paper IV-A / IV-B) closed on a pose read from tf:
// `pose_frame` -> `base_frame`, i.e. odom (encoder-only scheme) or map (ICP-updated scheme).
// Safety: no pose, or a pose older than `pose_timeout`, stops the chair at once. With
// `obstacle_points` set (the obstacle Kinect's cloud), forward motion also stops when
// something is inside `stop_distance` ahead of the footprint, and when that cloud is older
// than `obstacle_timeout` (a blind chair does not drive). An obstacle stop holds until a new
// goal (the planner replans around it): the Kinect is blind nearer than 0.5 m, so "no longer
// seen" does not mean "gone". A stale cloud stops only until the cloud is fresh again.
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <sensor_msgs/PointCloud2.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>

#include "wheelchair_nav/BaseControllerConfig.h"
#include "wheelchair_nav/ControllerState.h"
#include "wheelchair_nav/common/chair_profile.hpp"
#include "wheelchair_nav/control/obstacle_stop.hpp"
#include "wheelchair_nav/control/rotate_translate_controller.hpp"
#include "wheelchair_nav/ros/sensors/cloud_points.hpp"
#include "wheelchair_nav/ros/sensors/cloud_validation.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/common/static_transform_keeper.hpp"
#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

struct BaseControllerNodeConfig {
  std::string chair_file;
  std::string chair_name;
  RotateTranslateConfig control;
  std::string pose_frame = "odom";
  std::string base_frame = "base_link";
  double control_rate = 20.0;   // Hz
  double pose_timeout = 0.5;    // s: older pose = stale = stop
  double transform_timeout = 0.1;  // s to wait for a goal's frame transform
  std::string obstacle_points;      // the obstacle Kinect's cloud topic; empty: no obstacle stop
  ObstacleStopConfig obstacle;
  double obstacle_timeout = 0.5;    // s: an older obstacle cloud stops forward motion
  int obstacle_stride = 4;          // every n-th pixel of every n-th row is checked
  double clock_timeout = 0.5;       // s of wall time with sim time standing still: a zero command
};

class BaseControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "base_controller", &readConfig);
    // dynamic_reconfigure starts from the private parameters of the same names: they get the
    // chair profile's limits, else its defaults would replace them at the first callback.
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.setParam("max_linear_velocity", config_.control.max_linear_velocity);
    pnh.setParam("max_angular_velocity", config_.control.max_angular_velocity);
    pnh.setParam("max_linear_acceleration", config_.control.max_linear_acceleration);
    pnh.setParam("max_angular_acceleration", config_.control.max_angular_acceleration);
    NODELET_INFO("base_controller: chair '%s' (%s): limits %.2f m/s, %.2f rad/s, %.2f m/s^2, %.2f rad/s^2",
                 config_.chair_name.c_str(), config_.chair_file.c_str(), config_.control.max_linear_velocity,
                 config_.control.max_angular_velocity, config_.control.max_linear_acceleration,
                 config_.control.max_angular_acceleration);
    controller_ = std::make_unique<RotateTranslateController>(config_.control);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    static_keeper_ = std::make_unique<StaticTransformKeeper>(nh, *tf_buffer_);
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    state_pub_ = nh.advertise<ControllerState>("controller_state", 10, true);
    goal_sub_ = nh.subscribe("waypoints", 2, &BaseControllerNodelet::onWaypoints, this);
    if (!config_.obstacle_points.empty())
      obstacle_sub_ = nh.subscribe(config_.obstacle_points, 1, &BaseControllerNodelet::onObstacleCloud, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / config_.control_rate), &BaseControllerNodelet::onTimer, this);
    // With sim time (a simulator, a bag) the control timer stops when the clock does, and the
    // last command would stand: a wall-clock watch sends the stop itself.
    if (ros::Time::isSimTime())
      clock_watch_ = nh.createWallTimer(ros::WallDuration(0.1), &BaseControllerNodelet::onClockWatch, this);
    // Live tuning: the server starts from the loaded parameters (same names) and calls back once.
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<BaseControllerConfig>>(reconfigure_mutex_, getPrivateNodeHandle());
    reconfigure_->setCallback([this](BaseControllerConfig& c, uint32_t) { onReconfigure(c); });
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("base controller", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    {
      // The timer and a latched path on waypoints may already be running: same lock as theirs.
      std::lock_guard<std::mutex> lock(control_mutex_);
      publishState(ros::Time::now());
    }
    NODELET_INFO("base_controller: pose from %s -> %s at %.0f Hz, stops on pose older than %.2f s",
                 config_.pose_frame.c_str(), config_.base_frame.c_str(), config_.control_rate, config_.pose_timeout);
  }

  static BaseControllerNodeConfig readConfig(const ParamReader& p) {
    BaseControllerNodeConfig c;
    RotateTranslateConfig& k = c.control;
    // The limits are the chair's: its profile's controller block (live tuning: dynamic_reconfigure).
    c.chair_file = p.nonEmpty("chair_file", packageDirectory() + "/config/chairs/paper.yaml");
    const ChairProfile chair = loadChairProfile(c.chair_file);
    c.chair_name = chair.name;
    k.max_linear_velocity = chair.controller.max_linear_velocity;
    k.max_angular_velocity = chair.controller.max_angular_velocity;
    k.max_linear_acceleration = chair.controller.max_linear_acceleration;
    k.max_angular_acceleration = chair.controller.max_angular_acceleration;
    for (const auto& [name, value] : {std::pair<const char*, double>{"max_linear_velocity", k.max_linear_velocity},
                                      {"max_angular_velocity", k.max_angular_velocity},
                                      {"max_linear_acceleration", k.max_linear_acceleration},
                                      {"max_angular_acceleration", k.max_angular_acceleration}}) {
      double given = value;
      if (p.handle().getParam(name, given) && given != value)
        ROS_WARN("base_controller: parameter '%s' = %g ignored at start-up: the limit is the chair profile's (%g, "
                 "%s)", p.handle().resolveName(name).c_str(), given, value, c.chair_file.c_str());
    }
    k.min_linear_velocity = p.get("min_linear_velocity", k.min_linear_velocity);
    k.min_angular_velocity = p.get("min_angular_velocity", k.min_angular_velocity);
    k.rotation_gain = p.get("rotation_gain", k.rotation_gain);
    k.translation_gain = p.get("translation_gain", k.translation_gain);
    k.heading_correction_gain = p.get("heading_correction_gain", k.heading_correction_gain);
    k.rotate_tolerance = p.get("rotate_tolerance", k.rotate_tolerance);
    k.realign_threshold = p.get("realign_threshold", k.realign_threshold);
    k.position_tolerance = p.get("position_tolerance", k.position_tolerance);
    k.final_heading_tolerance = p.get("final_heading_tolerance", k.final_heading_tolerance);
    p.require(k.validate());
    c.pose_frame = p.nonEmpty("pose_frame", c.pose_frame);
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    ParamReader::requireUniqueFrames({{"pose_frame", c.pose_frame}, {"base_frame", c.base_frame}});
    c.control_rate = p.positive("control_rate", c.control_rate);
    c.pose_timeout = p.positive("pose_timeout", c.pose_timeout);
    c.transform_timeout = p.nonNegative("transform_timeout", c.transform_timeout);
    c.obstacle_points = p.get("obstacle_points", c.obstacle_points);
    ObstacleStopConfig& o = c.obstacle;
    o.stop_distance = p.get("stop_distance", o.stop_distance);
    o.front_offset = p.get("footprint_front", o.front_offset);
    o.half_width = p.get("corridor_half_width", o.half_width);
    o.height_min = p.get("obstacle_height_min", o.height_min);
    o.height_max = p.get("obstacle_height_max", o.height_max);
    o.min_points = p.get("obstacle_min_points", o.min_points);
    p.require(o.validate());
    c.obstacle_timeout = p.positive("obstacle_timeout", c.obstacle_timeout);
    c.obstacle_stride = p.get("obstacle_stride", c.obstacle_stride);
    if (c.obstacle_stride < 1) p.fail("obstacle_stride", "must be >= 1");
    c.clock_timeout = p.positive("clock_timeout", c.clock_timeout);
    return c;
  }

  void onReconfigure(const BaseControllerConfig& c) {
    std::lock_guard<std::mutex> lock(control_mutex_);
    RotateTranslateConfig k = controller_->config();
    k.max_linear_velocity = c.max_linear_velocity;
    k.max_angular_velocity = c.max_angular_velocity;
    k.max_linear_acceleration = c.max_linear_acceleration;
    k.max_angular_acceleration = c.max_angular_acceleration;
    k.min_linear_velocity = c.min_linear_velocity;
    k.min_angular_velocity = c.min_angular_velocity;
    k.rotation_gain = c.rotation_gain;
    k.translation_gain = c.translation_gain;
    k.heading_correction_gain = c.heading_correction_gain;
    k.rotate_tolerance = c.rotate_tolerance;
    k.realign_threshold = c.realign_threshold;
    k.position_tolerance = c.position_tolerance;
    k.final_heading_tolerance = c.final_heading_tolerance;
    try {
      controller_->setConfig(k);
      NODELET_INFO("base_controller: limits %.2f m/s, %.2f rad/s; gains %.2f / %.2f / %.2f", k.max_linear_velocity,
                   k.max_angular_velocity, k.rotation_gain, k.translation_gain, k.heading_correction_gain);
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR("base_controller: reconfigure refused (%s); the previous limits and gains stay", e.what());
    }
  }

  void onWaypoints(const nav_msgs::Path::ConstPtr& path) {
    std::lock_guard<std::mutex> control_lock(control_mutex_);
    ++goal_id_;
    {
      std::lock_guard<std::mutex> lock(obstacle_mutex_);
      obstacle_hold_.clear();  // a new goal: the planner has seen the obstacle
    }
    if (path->poses.empty()) {
      controller_->cancel();
      reason_ = "cancelled";
      stopNow();
      NODELET_INFO("base_controller: goal %u is empty: cancelled, stopping", goal_id_.load());
      publishState(path->header.stamp);
      return;
    }
    std::vector<Waypoint> waypoints;
    const std::string frame = path->header.frame_id.empty() ? config_.pose_frame : path->header.frame_id;
    try {
      geometry_msgs::TransformStamped to_pose_frame;
      if (frame != config_.pose_frame)
        to_pose_frame = tf_buffer_->lookupTransform(config_.pose_frame, frame, ros::Time(0),
                                                    ros::Duration(config_.transform_timeout));
      for (const auto& stamped : path->poses) {
        geometry_msgs::Pose pose = stamped.pose;
        if (frame != config_.pose_frame) tf2::doTransform(stamped.pose, pose, to_pose_frame);
        Waypoint wp{pose.position.x, pose.position.y, std::nullopt};
        if (!std::isfinite(wp.x) || !std::isfinite(wp.y)) throw std::runtime_error("waypoint is not finite");
        waypoints.push_back(wp);
      }
      const auto& q = path->poses.back().pose.orientation;
      if (q.x != 0 || q.y != 0 || q.z != 0 || q.w != 0) {  // an all-zero quaternion means "any heading"
        geometry_msgs::Pose last = path->poses.back().pose;
        if (frame != config_.pose_frame) tf2::doTransform(path->poses.back().pose, last, to_pose_frame);
        waypoints.back().yaw = tf2::getYaw(last.orientation);
      }
    } catch (const std::exception& e) {
      NODELET_ERROR("base_controller: goal %u rejected: %s", goal_id_.load(), e.what());
      controller_->cancel();
      reason_ = std::string("goal rejected: ") + e.what();
      stopNow();
      publishState(path->header.stamp);
      return;
    }
    controller_->setWaypoints(std::move(waypoints));
    reason_.clear();
    last_update_ = ros::Time();
    NODELET_INFO("base_controller: goal %u with %zu waypoints", goal_id_.load(), controller_->waypointCount());
    publishState(path->header.stamp);
  }

  void onObstacleCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    // A malformed cloud is not a fresh view: the obstacle camera goes stale and forward motion stops.
    if (const std::string problem = cloudProblem(*msg); !problem.empty()) {
      NODELET_ERROR_THROTTLE(5.0, "base_controller: malformed obstacle cloud ignored: %s", problem.c_str());
      return;
    }
    Eigen::Isometry3f T_base_cloud;
    try {  // the extrinsic: static
      T_base_cloud = toIsometry(tf_buffer_->lookupTransform(config_.base_frame, msg->header.frame_id, ros::Time(0)).transform).cast<float>();
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "base_controller: obstacle cloud not placed: %s", e.what());
      return;
    }
    const std::vector<Eigen::Vector3f> points = stridedFinitePoints(*msg, config_.obstacle_stride, T_base_cloud);
    const double distance = obstacleDistanceAhead(points, config_.obstacle);
    std::lock_guard<std::mutex> lock(obstacle_mutex_);
    obstacle_distance_ = distance;
    obstacle_stamp_ = msg->header.stamp;
  }

  /// Why forward motion must stop now ("" when it may go on).
  std::string obstacleStopReason(const ros::Time& now) {
    if (config_.obstacle_points.empty()) return "";
    std::lock_guard<std::mutex> lock(obstacle_mutex_);
    if (obstacle_stamp_.isZero() || (now - obstacle_stamp_).toSec() > config_.obstacle_timeout) return "stale obstacle camera";
    if (obstacle_distance_ < config_.obstacle.stop_distance && obstacle_hold_.empty()) {
      char why[96];
      std::snprintf(why, sizeof why, "obstacle %.2f m ahead (held until a new goal)", obstacle_distance_);
      obstacle_hold_ = why;
    }
    return obstacle_hold_;
  }

  void onTimer(const ros::TimerEvent& event) {
    std::lock_guard<std::mutex> control_lock(control_mutex_);
    const ros::Time now = event.current_real;
    const ControllerPhase before = controller_->phase();
    const bool active = before != ControllerPhase::kIdle && before != ControllerPhase::kDone;

    geometry_msgs::TransformStamped pose_tf;
    bool stale = true;
    try {
      pose_tf = tf_buffer_->lookupTransform(config_.pose_frame, config_.base_frame, ros::Time(0));
      stale = (now - pose_tf.header.stamp).toSec() > config_.pose_timeout;
      pose_age_ = (now - pose_tf.header.stamp).toSec();
    } catch (const tf2::TransformException& e) {
      if (active) NODELET_WARN_THROTTLE(1.0, "base_controller: no pose %s -> %s: %s", config_.pose_frame.c_str(),
                                        config_.base_frame.c_str(), e.what());
    }
    const bool stale_changed = stale != pose_stale_;
    pose_stale_ = stale;
    if (!active) {
      if (stale_changed || now - last_state_publish_ > ros::Duration(1.0)) publishState(now);
      return;
    }
    if (stale) {
      NODELET_WARN_THROTTLE(1.0, "base_controller: pose %s -> %s is stale (%.2f s old): stopping",
                            config_.pose_frame.c_str(), config_.base_frame.c_str(),
                            pose_tf.header.stamp.isZero() ? -1.0 : (now - pose_tf.header.stamp).toSec());
      reason_ = "stale pose";
      stopNow();
      last_update_ = ros::Time();
      if (stale_changed) publishState(now);
      return;
    }
    const Pose2D pose{pose_tf.transform.translation.x, pose_tf.transform.translation.y,
                      tf2::getYaw(pose_tf.transform.rotation)};
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
      NODELET_ERROR_THROTTLE(1.0, "base_controller: pose %s -> %s is not finite: stopping", config_.pose_frame.c_str(),
                             config_.base_frame.c_str());
      reason_ = "non-finite pose";
      stopNow();
      return;
    }
    const std::string previous_reason = reason_;
    reason_.clear();
    const double dt = last_update_.isZero() ? 1.0 / config_.control_rate : (now - last_update_).toSec();
    last_update_ = now;
    const VelocityCommand cmd = controller_->update(pose, std::max(dt, 0.0));
    const std::string blocked = cmd.linear > 0.0 ? obstacleStopReason(now) : "";
    if (!blocked.empty()) {
      // Turning in place stays allowed (the footprint is round); driving ahead does not.
      NODELET_WARN_THROTTLE(1.0, "base_controller: %s: stopping", blocked.c_str());
      reason_ = blocked;
      stopNow();
      last_update_ = ros::Time();
      if (previous_reason != blocked || stale_changed) publishState(now);
      return;
    }
    if (!previous_reason.empty() || stale_changed) publishState(now);  // resumed
    geometry_msgs::Twist twist;
    twist.linear.x = cmd.linear;
    twist.angular.z = cmd.angular;
    cmd_pub_.publish(twist);
    if (controller_->phase() != before || controller_->waypointIndex() != last_index_) publishState(now);
  }

  void onClockWatch(const ros::WallTimerEvent&) {
    const ros::Time now = ros::Time::now();
    const ros::WallTime wall = ros::WallTime::now();
    if (now.isZero()) return;  // no clock yet
    std::lock_guard<std::mutex> lock(clock_mutex_);
    if (now != clock_seen_) {
      if (clock_paused_) {
        clock_pause_s_ = (wall - clock_seen_wall_).toSec();
        clock_resumed_ = now;
        NODELET_WARN("base_controller: the clock runs again after standing still for %.1f s (wall)", clock_pause_s_);
      }
      clock_paused_ = false;
      clock_seen_ = now;
      clock_seen_wall_ = wall;
      return;
    }
    if (!clock_paused_ && (wall - clock_seen_wall_).toSec() > config_.clock_timeout) {
      clock_paused_ = true;
      cmd_pub_.publish(geometry_msgs::Twist());
      NODELET_WARN("base_controller: ROS time has stood still at %.3f for %.1f s (wall): the simulation or bag "
                   "paused? zero velocity sent; control resumes with the clock", now.toSec(), config_.clock_timeout);
    }
  }

  // A stop for the person's safety is an ERROR (stale pose) or a WARN (obstacle, blind camera).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::string phase, reason;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      phase = last_phase_;
      reason = last_reason_;
    }
    using diagnostic_msgs::DiagnosticStatus;
    if (phase == "stopped" && reason == "stale pose") s.summary(DiagnosticStatus::ERROR, "stopped: stale pose");
    else if (phase == "stopped") s.summary(DiagnosticStatus::WARN, "stopped: " + reason);
    else if (pose_stale_) s.summary(DiagnosticStatus::WARN, "idle, pose stale: a goal would not be driven");
    else if (const std::string pause = recentClockPause(); !pause.empty()) s.summary(DiagnosticStatus::WARN, pause);
    else s.summary(DiagnosticStatus::OK, phase);
    s.add("phase", phase);
    s.add("reason", reason);
    s.add("goal id", goal_id_.load());
    s.add("pose source", config_.pose_frame + " -> " + config_.base_frame);
    s.add("pose age [s]", pose_age_.load());
    s.add("pose stale", pose_stale_.load());
    if (!config_.obstacle_points.empty()) {
      std::lock_guard<std::mutex> lock(obstacle_mutex_);
      s.add("obstacle ahead [m]", obstacle_distance_);
      s.add("obstacle cloud age [s]", obstacle_stamp_.isZero() ? -1.0 : (ros::Time::now() - obstacle_stamp_).toSec());
    }
  }

  /// "the clock stood still for 3.0 s (wall) ..." within 3 s of ROS time after it ran again.
  std::string recentClockPause() {
    std::lock_guard<std::mutex> lock(clock_mutex_);
    if (clock_resumed_.isZero() || (ros::Time::now() - clock_resumed_).toSec() > 3.0) return "";
    char text[128];
    std::snprintf(text, sizeof text, "the clock stood still for %.1f s (wall): a zero velocity was sent", clock_pause_s_);
    return text;
  }

  void stopNow() {
    controller_->stop();
    cmd_pub_.publish(geometry_msgs::Twist());
  }

  void publishState(const ros::Time& stamp) {
    ControllerState state;
    state.header.stamp = stamp;
    const ControllerPhase phase = controller_->phase();
    const bool active = phase != ControllerPhase::kIdle && phase != ControllerPhase::kDone;
    state.phase = active && !reason_.empty() ? "stopped" : toString(phase);
    state.reason = reason_;
    state.goal_id = goal_id_;
    state.waypoint_index = controller_->waypointIndex();
    state.waypoint_count = controller_->waypointCount();
    state.pose_stale = pose_stale_;
    state_pub_.publish(state);
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      last_phase_ = state.phase;
      last_reason_ = state.reason;
    }
    last_state_publish_ = stamp;
    last_index_ = controller_->waypointIndex();
  }

  BaseControllerNodeConfig config_;
  std::mutex control_mutex_;  // the controller and its goal: timer, goals and reconfigure
  std::unique_ptr<RotateTranslateController> controller_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<StaticTransformKeeper> static_keeper_;
  ros::Publisher cmd_pub_, state_pub_;
  ros::Subscriber goal_sub_, obstacle_sub_;
  ros::Timer timer_;
  ros::WallTimer clock_watch_;
  std::mutex clock_mutex_;  // the clock watch's state
  ros::Time clock_seen_, clock_resumed_;
  ros::WallTime clock_seen_wall_;
  bool clock_paused_ = false;
  double clock_pause_s_ = 0.0;
  std::mutex obstacle_mutex_;
  double obstacle_distance_ = std::numeric_limits<double>::infinity();
  ros::Time obstacle_stamp_;
  std::string obstacle_hold_;  // why forward motion stays stopped until a new goal
  ros::Time last_update_, last_state_publish_;
  std::atomic<uint32_t> goal_id_{0};
  size_t last_index_ = 0;
  std::atomic<bool> pose_stale_{true};
  std::atomic<double> pose_age_{-1.0};
  std::string reason_;
  std::mutex state_mutex_;  // the last published phase and reason, for the diagnostics
  std::string last_phase_ = "idle", last_reason_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<BaseControllerConfig>> reconfigure_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::BaseControllerNodelet, nodelet::Nodelet)
