// Global planning (paper V-C): A* on the inflated obstacle grid, then OMPL's PathSimplifier
// (shortcuts and B-spline) under the same grid check, so the smoothed path stays free. Goals
// come from rviz's 2D Nav Goal (move_base_simple/goal) or the move_base action
// (move_base_msgs/MoveBaseAction: feedback, preemption, cancel, a result with its reason);
// ~make_plan (nav_msgs/GetPlan) plans without driving. The waypoints go to the base
// controller; when new obstacles cut the current path it replans from where the chair is. A
// goal that cannot be planned gives a clear status (planner/status), a log line and no motion.
// Whether an action goal succeeded is the controller's word (controller_state), checked
// against the chair's pose; NavigationGoalTracker holds that policy. The grid may change origin
// and size between messages (a growing or rolling map); with unknown_is_free a goal beyond it
// is planned on the grid grown by unknown cells to reach it (off_map_margin, max_grid_cells).
#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wheelchair_nav/ControllerState.h>
#include <tf2_ros/buffer.h>

#include <memory>
#include <mutex>

#include "wheelchair_nav/planning/global_planner.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"
#include "wheelchair_nav/ros/mapping/grid_conversions.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/planning/path_messages.hpp"

namespace wheelchair_nav {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

class PathPlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "path_planner", &readPathPlannerNodeConfig<ParamReader>);
    planner_ = std::make_unique<GlobalPlanner>(config_);
    tf_ = std::make_unique<TfListening>(nh);
    waypoints_pub_ = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
    status_pub_ = nh.advertise<std_msgs::String>("planner/status", 1, true);
    // Everything the callbacks use exists before the first subscription: the manager's threads
    // run a callback as soon as its subscriber exists, while onInit goes on (controller_state
    // is latched: it arrives at once, and its callback reaches action_).
    tracker_ = std::make_unique<NavigationGoalTracker>(config_.goal);
    // Its callbacks come through this nodelet's queue, one at a time, like the others.
    action_ = std::make_unique<MoveBaseServer>(nh, config_.action_name, false);
    action_->registerGoalCallback([this] { onActionGoal(); });
    action_->registerPreemptCallback([this] { onActionPreempt(); });
    grid_sub_ = nh.subscribe("obstacle_map/inflated", 1, &PathPlannerNodelet::onGrid, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &PathPlannerNodelet::onGoal, this);
    plan_srv_ = getPrivateNodeHandle().advertiseService("make_plan", &PathPlannerNodelet::onMakePlan, this);
    controller_sub_ = nh.subscribe("controller_state", 10, &PathPlannerNodelet::onControllerState, this);
    action_->start();
    feedback_timer_ = nh.createTimer(ros::Duration(1.0 / config_.feedback_rate), &PathPlannerNodelet::onFeedbackTimer, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("path planner", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    reportPlanner(s, status_, grid_.has_value(), active_.has_value(), tracker_ && tracker_->active(),
                  grid_stamp_.isZero() ? -1.0 : (ros::Time::now() - grid_stamp_).toSec());
  }

  using ChairPosition = StampedPlanarPose;

  /// The chair's latest pose in the map frame, waiting up to `wait` s for one.
  std::optional<ChairPosition> chairPosition(double wait) {
    std::string why;
    const std::optional<ChairPosition> chair = latestPlanarPose(tf_->buffer, config_.map_frame, config_.base_frame, wait, &why);
    if (!chair)
      NODELET_WARN_THROTTLE(2.0, "path_planner: no pose of the chair (%s -> %s): %s", config_.map_frame.c_str(),
                            config_.base_frame.c_str(), why.c_str());
    return chair;
  }

  /// The goal in the map frame (goalInFrame), or nothing (logged, why in *why).
  std::optional<Eigen::Vector3d> goalInMap(const geometry_msgs::PoseStamped& goal, std::string* why) {
    const std::optional<Eigen::Vector3d> in_map = goalInFrame(tf_->buffer, goal, config_.map_frame, config_.tf_timeout, why);
    if (!in_map) NODELET_ERROR_THROTTLE(1.0, "path_planner: %s", why->c_str());
    return in_map;
  }

  nav_msgs::Path toPath(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                        const ros::Time& stamp) const { return toPathMsg(waypoints, final_yaw, start_yaw, stamp, config_.map_frame); }

  /// Every path to the controller goes here: the controller numbers them all, and the action's
  /// tracker counts them to know which controller_state is about its goal.
  void sendToController(const nav_msgs::Path& path) {
    waypoints_pub_.publish(path);
    tracker_->pathSent(ros::Time::now().toSec());
  }

  /// An empty path stops the chair (the controller cancels); the planner forgets the goal.
  void stopChair(const ros::Time& stamp) {
    sendToController(toPath({}, NAN, 0.0, stamp));
    path_pub_.publish(toPath({}, NAN, 0.0, stamp));
    active_.reset();
    goal_.reset();
  }

  void report(const std::string& status) {
    status_.add(status);
    std_msgs::String msg;
    msg.data = status;
    status_pub_.publish(msg);
  }

  /// Plans from the chair to the goal and drives it, or stops the chair with a clear status.
  /// The outputs carry the stamp of the chair's pose the plan starts from.
  void planAndDrive(const char* why) {
    const std::optional<ChairPosition> start = chairPosition(config_.tf_timeout);
    if (!start) {
      report("failed: no pose of the chair");
      endActionGoal(tracker_->planFailed("no pose of the chair (" + config_.map_frame + " -> " + config_.base_frame + ")"));
      return;
    }
    const PlanOutcome o = planner_->plan(grid_ ? &*grid_ : nullptr, start->xy, goal_->head<2>());
    const ros::Time& stamp = start->stamp;
    const std::string status = o.statusLine(why);
    if (!o.succeeded()) {
      NODELET_ERROR("path_planner: goal (%.2f, %.2f) %s; the chair stays where it is", goal_->x(), goal_->y(),
                    status.c_str());
      report(status);
      stopChair(stamp);  // an empty path cancels: no motion
      endActionGoal(tracker_->planFailed("not plannable: " + status.substr(std::string("failed: ").size())));
      return;
    }
    active_ = o.waypoints;
    const nav_msgs::Path path = toPath(o.waypoints, (*goal_)[2], start->yaw, stamp);
    sendToController(forController(path, (*goal_)[2]));
    path_pub_.publish(path);
    NODELET_INFO("path_planner: %s", status.c_str());
    report(status);
  }

  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (action_->isActive()) {
      NODELET_INFO("path_planner: a goal on move_base_simple/goal preempts the move_base action's goal");
      tracker_->clear();
      action_->setPreempted(move_base_msgs::MoveBaseResult(), "replaced by a goal on move_base_simple/goal");
    }
    std::string why;
    const std::optional<Eigen::Vector3d> goal = goalInMap(*msg, &why);
    if (!goal) {
      report("failed: goal not usable (frame or values)");
      stopChair(msg->header.stamp);
      return;
    }
    goal_ = goal;
    planAndDrive("planned");
  }

  // The move_base action. A new goal while one is active preempts it: SimpleActionServer
  // reports the old one PREEMPTED on acceptNewGoal, and the new path replaces the old one
  // without a stop in between.
  void onActionGoal() {
    std::lock_guard<std::mutex> lock(mutex_);
    const move_base_msgs::MoveBaseGoal::ConstPtr goal = action_->acceptNewGoal();
    tracker_->clear();
    if (!goal) return;
    const geometry_msgs::PoseStamped& target = goal->target_pose;
    if (action_->isPreemptRequested()) {  // cancelled while still pending
      stopChair(target.header.stamp);
      action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled before it started");
      return;
    }
    NODELET_INFO("path_planner: move_base goal (%.2f, %.2f) in '%s'", target.pose.position.x, target.pose.position.y,
                 target.header.frame_id.c_str());
    std::string why;
    const std::optional<Eigen::Vector3d> in_map = goalInMap(target, &why);
    if (!in_map) {
      report("failed: goal not usable (frame or values)");
      if (goal_) stopChair(target.header.stamp);  // the goal it preempted was being driven
      NODELET_ERROR("path_planner: move_base goal aborted: %s", why.c_str());
      action_->setAborted(move_base_msgs::MoveBaseResult(), why);
      return;
    }
    if (tracker_->start(in_map->head<2>(), ros::Time::now().toSec()) != GoalVerdict::kActive) {
      endActionGoal(tracker_->verdict());
      return;
    }
    goal_ = in_map;
    planAndDrive("planned");
  }

  /// A cancel (a new goal also calls this first: that one replaces the path itself).
  void onActionPreempt() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (action_->isNewGoalAvailable() || !action_->isActive()) return;
    tracker_->clear();
    stopChair(ros::Time::now());
    report("cancelled (move_base action)");
    NODELET_INFO("path_planner: move_base goal cancelled: stopping");
    action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
  }

  /// Ends the action's goal on a verdict of the tracker (nothing while it is active or none).
  void endActionGoal(GoalVerdict verdict) {
    if (!action_->isActive()) return;
    if (verdict == GoalVerdict::kSucceeded) {
      NODELET_INFO("path_planner: move_base goal succeeded: %s", tracker_->text().c_str());
      active_.reset();
      goal_.reset();
      action_->setSucceeded(move_base_msgs::MoveBaseResult(), tracker_->text());
    } else if (verdict == GoalVerdict::kAborted) {
      NODELET_ERROR("path_planner: move_base goal aborted: %s", tracker_->text().c_str());
      if (goal_) stopChair(ros::Time::now());
      action_->setAborted(move_base_msgs::MoveBaseResult(), tracker_->text());
    }
  }

  static std::optional<Eigen::Vector2d> xyOf(const std::optional<ChairPosition>& chair) {
    return chair ? std::optional<Eigen::Vector2d>(chair->xy) : std::nullopt;
  }

  void onControllerState(const ControllerState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ControllerReport report{msg->goal_id, msg->phase, msg->reason};
    // Only a "done" is checked against the pose: then wait for it as a goal would.
    const double wait = msg->phase == "done" && tracker_->controllerOnGoal() ? config_.tf_timeout : 0.0;
    endActionGoal(tracker_->onControllerReport(report, ros::Time::now().toSec(), xyOf(chairPosition(wait))));
  }

  /// The action's feedback (the chair's pose, at its stamp) and the tracker's timeouts.
  void onFeedbackTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!action_->isActive()) return;
    const std::optional<ChairPosition> chair = chairPosition(0.0);
    if (chair) {
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position = planarPose(chair->xy, chair->yaw, config_.map_frame, chair->stamp);
      action_->publishFeedback(feedback);
    }
    endActionGoal(tracker_->update(ros::Time::now().toSec(), xyOf(chair)));
  }

  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      grid_ = fromOccupancyGridMsg(*msg);
      grid_stamp_ = msg->header.stamp;
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR_THROTTLE(5.0, "path_planner: obstacle map ignored: %s", e.what());
      return;
    }
    if (!active_ || !goal_) return;
    // Replan when a new obstacle cuts what is left of the path (from the chair on).
    const std::optional<ChairPosition> chair = chairPosition(config_.tf_timeout);
    if (!chair) return;
    if (planner_->blocked(*grid_, *active_, chair->xy))
      planAndDrive("replanned (new obstacle on the path)");
  }

  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string why;
    const std::optional<Eigen::Vector3d> goal = goalInMap(req.goal, &why);
    std::optional<ChairPosition> start;
    if (req.start.header.frame_id.empty()) start = chairPosition(config_.tf_timeout);
    else if (const auto s = goalInMap(req.start, &why)) start = ChairPosition{s->head<2>(), (*s)[2], req.start.header.stamp};
    if (!goal || !start) return true;  // an empty plan: failure
    const PlanOutcome o = planner_->plan(grid_ ? &*grid_ : nullptr, start->xy, goal->head<2>());
    if (o.status == PlanStatus::kSuccess) res.plan = toPath(o.waypoints, (*goal)[2], start->yaw, start->stamp);
    else res.plan.header.frame_id = config_.map_frame;
    NODELET_INFO("path_planner: make_plan: %s", toString(o.status));
    return true;
  }

  PathPlannerNodeConfig config_;
  std::mutex mutex_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::optional<Grid2D> grid_;
  std::optional<Eigen::Vector3d> goal_;
  std::optional<std::vector<Eigen::Vector2d>> active_;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  ros::Publisher waypoints_pub_, path_pub_, status_pub_;
  ros::Subscriber grid_sub_, goal_sub_, controller_sub_;
  ros::ServiceServer plan_srv_;
  std::unique_ptr<NavigationGoalTracker> tracker_;  // the action goal's state, against the controller's reports
  std::unique_ptr<MoveBaseServer> action_;
  ros::Timer feedback_timer_;
  PlannerStatusLog status_;
  ros::Time grid_stamp_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::PathPlannerNodelet, nodelet::Nodelet)
