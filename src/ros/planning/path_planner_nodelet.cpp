// Global planning (paper V-C): A* on the inflated obstacle grid, then OMPL's PathSimplifier
// (shortcuts and B-spline) under the same grid check, so the smoothed path stays free. Goals
// come from rviz's 2D Nav Goal (move_base_simple/goal) or the move_base action
// (move_base_msgs/MoveBaseAction: feedback, preemption, cancel, a result with its reason);
// ~make_plan (nav_msgs/GetPlan) plans without driving. The waypoints go to the base
// controller; when new obstacles cut the current path it replans from where the chair is. A
// goal that cannot be planned gives a clear status (planner/status), a log line and no motion.
// Whether an action goal succeeded is the controller's word (controller_state), checked
// against the chair's pose (NavigationGoalTracker). The grid may grow or roll; with
// unknown_is_free a goal beyond it is planned on it grown by unknown cells (off_map_margin).
// Every end of a goal (succeeded, aborted, preempted, cancelled, failed) sends an empty path:
// the latched `waypoints` never holds a finished goal, nor a failed goal the one it replaced.
// A pose jump (the controller's "pose jumped", or a goal in another frame placed elsewhere
// now: initialpose) stops the chair and replans from where it is.
// Lock order: mutex_, then the action server's lock, always. actionlib calls the goal and the
// preempt callbacks with its lock held: they only queue the work (callLater) on this nodelet's
// queue, where it runs under mutex_ like every other callback, so no thread ever holds the
// server's lock while it waits for mutex_.
#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <wheelchair_nav/ControllerState.h>

#include <memory>
#include <mutex>

#include "wheelchair_nav/control/pose_jump_detector.hpp"
#include "wheelchair_nav/planning/global_planner.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"
#include "wheelchair_nav/ros/mapping/grid_conversions.hpp"
#include "wheelchair_nav/ros/common/guarded_callback.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"
#include "wheelchair_nav/ros/planning/deferred_call.hpp"
#include "wheelchair_nav/ros/planning/planner_io.hpp"
#include "wheelchair_nav/ros/planning/placed_goal.hpp"

namespace wheelchair_nav {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

class PathPlannerNodelet : public nodelet::Nodelet {
 public:
  ~PathPlannerNodelet() override {
    if (action_) getNodeHandle().getCallbackQueue()->removeByID(owner());  // deferred work on `this`
  }

 private:
  uint64_t owner() const { return reinterpret_cast<uint64_t>(this); }
  void later(std::function<void()> f) { callLater(*getNodeHandle().getCallbackQueue(), owner(), std::move(f)); }

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "path_planner", &readPathPlannerNodeConfig<ParamReader>);
    planner_ = std::make_unique<GlobalPlanner>(config_);
    // Everything the callbacks use exists before the first subscription: the manager's threads
    // run a callback as soon as its subscriber exists, while onInit goes on (controller_state
    // is latched: it arrives at once, and its callback reaches action_).
    tracker_ = std::make_unique<NavigationGoalTracker>(config_.goal);
    io_ = std::make_unique<PlannerIo>(nh, config_, *tracker_);
    // Its callbacks come with its lock held: they queue the work (the lock order above).
    action_ = std::make_unique<MoveBaseServer>(nh, config_.action_name, false);
    action_->registerGoalCallback([this] { later(callbacks_.wrap("move_base goal", [this] { onActionGoal(); })); });
    action_->registerPreemptCallback([this] { later(callbacks_.wrap("move_base preempt", [this] { onActionPreempt(); })); });
    grid_sub_ = callbacks_.subscribe(nh, "obstacle_map/inflated", 1, &PathPlannerNodelet::onGrid, this);
    goal_sub_ = callbacks_.subscribe(nh, "move_base_simple/goal", 1, &PathPlannerNodelet::onGoal, this);
    plan_srv_ = callbacks_.service(getPrivateNodeHandle(), "make_plan", &PathPlannerNodelet::onMakePlan, this);
    controller_sub_ = callbacks_.subscribe(nh, "controller_state", 10, &PathPlannerNodelet::onControllerState, this);
    action_->start();
    feedback_timer_ = callbacks_.timer(nh, "feedback", ros::Duration(1.0 / config_.feedback_rate), &PathPlannerNodelet::onFeedbackTimer, this);
    diagnostics_ = std::make_unique<NodeletDiagnostics>(nh, getPrivateNodeHandle(), getName());
    diagnostics_->add("path planner", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
    callbacks_.addTo(*diagnostics_);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    reportPlanner(s, io_->status(), grid_.has_value(), active_.has_value(), tracker_ && tracker_->active(),
                  grid_stamp_.isZero() ? -1.0 : (ros::Time::now() - grid_stamp_).toSec());
  }

  using ChairPosition = StampedPlanarPose;
  std::optional<ChairPosition> chairPosition(double wait) const { return io_->chairPosition(wait); }

  /// An empty path stops the chair; the planner forgets the goal unless it plans it again at once.
  void stopChair(bool forget_goal = true) {
    io_->sendStop();
    active_.reset();
    if (!forget_goal) return;
    goal_.reset();
    placed_goal_.reset();
  }

  void report(const std::string& status) { io_->report(status); }

  /// The goal failed: ended with `why` if it is the action's, and the chair stopped either way.
  void failGoal(const std::string& status, const std::string& why) {
    report(status);
    endActionGoal(tracker_->planFailed(why));  // stops the chair when it ends the action's goal
    if (goal_) stopChair();  // the path it replaced must not resume (when the pose returns)
  }

  /// Plans from the chair to the goal and drives it, or stops the chair with a clear status.
  /// The outputs carry the stamp of the chair's pose the plan starts from.
  void planAndDrive(const std::string& why) {
    const std::optional<ChairPosition> start = chairPosition(config_.tf_timeout);
    if (!start)
      return failGoal("failed: no pose of the chair", "no pose of the chair (" + config_.map_frame + " -> " + config_.base_frame + ")");
    const PlanOutcome o = planner_->plan(grid_ ? &*grid_ : nullptr, start->xy, goal_->head<2>());
    const std::string status = o.statusLine(why);
    if (!o.succeeded()) {
      NODELET_ERROR("path_planner: goal (%.2f, %.2f) %s; the chair stays where it is", goal_->x(), goal_->y(),
                    status.c_str());
      return failGoal(status, "not plannable: " + status.substr(std::string("failed: ").size()));
    }
    active_ = o.waypoints;
    io_->sendPlan(o.waypoints, (*goal_)[2], start->yaw, start->stamp);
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
    const std::optional<Eigen::Vector3d> goal = io_->goalInMap(*msg, &why);
    if (!goal) {
      report("failed: goal not usable (frame or values)");
      stopChair();
      return;
    }
    setGoal(*msg, *goal);
    planAndDrive("planned");
  }

  void setGoal(const geometry_msgs::PoseStamped& given, const Eigen::Vector3d& in_map) {
    goal_ = in_map;
    placed_goal_.emplace(given, in_map);
  }

  // The move_base action. A new goal while one is active preempts it: SimpleActionServer
  // reports the old one PREEMPTED on acceptNewGoal, and the new path replaces the old one
  // without a stop in between. Run later than actionlib's callback (the lock order above).
  void onActionGoal() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!action_->isNewGoalAvailable()) return;  // taken already (two goals, one after the other)
    const move_base_msgs::MoveBaseGoal::ConstPtr goal = action_->acceptNewGoal();
    tracker_->clear();
    if (!goal) return;
    const geometry_msgs::PoseStamped& target = goal->target_pose;
    if (action_->isPreemptRequested()) {  // cancelled while still pending
      stopChair();
      action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled before it started");
      return;
    }
    NODELET_INFO("path_planner: move_base goal (%.2f, %.2f) in '%s'", target.pose.position.x, target.pose.position.y,
                 target.header.frame_id.c_str());
    std::string why;
    const std::optional<Eigen::Vector3d> in_map = io_->goalInMap(target, &why);
    if (!in_map) {
      report("failed: goal not usable (frame or values)");
      stopChair();  // the goal it preempted may have been driven
      NODELET_ERROR("path_planner: move_base goal aborted: %s", why.c_str());
      action_->setAborted(move_base_msgs::MoveBaseResult(), why);
      return;
    }
    if (tracker_->start(in_map->head<2>(), ros::Time::now().toSec()) != GoalVerdict::kActive) {
      endActionGoal(tracker_->verdict());
      return;
    }
    setGoal(target, *in_map);
    planAndDrive("planned");
  }

  /// A cancel (a new goal also calls this first: that one replaces the path itself).
  void onActionPreempt() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (action_->isNewGoalAvailable() || !action_->isActive()) return;
    tracker_->clear();
    stopChair();
    report("cancelled (move_base action)");
    NODELET_INFO("path_planner: move_base goal cancelled: stopping");
    action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
  }

  /// Ends the action's goal on a verdict of the tracker (nothing while it is active or none),
  /// with an empty path either way: the latched waypoints do not hold the finished goal.
  void endActionGoal(GoalVerdict verdict) {
    if (!action_->isActive() || (verdict != GoalVerdict::kSucceeded && verdict != GoalVerdict::kAborted)) return;
    stopChair();
    if (verdict == GoalVerdict::kSucceeded) {
      NODELET_INFO("path_planner: move_base goal succeeded: %s", tracker_->text().c_str());
      action_->setSucceeded(move_base_msgs::MoveBaseResult(), tracker_->text());
    } else {
      NODELET_ERROR("path_planner: move_base goal aborted: %s", tracker_->text().c_str());
      action_->setAborted(move_base_msgs::MoveBaseResult(), tracker_->text());
    }
  }

  /// The chair stops and the goal is planned again from where it is (a pose jump).
  void stopAndReplan(const std::string& why) {
    NODELET_WARN("path_planner: %s: stopping and planning again from the chair's pose", why.c_str());
    stopChair(false);
    planAndDrive("replanned (" + why + ")");
  }

  /// A goal in another frame placed elsewhere now (initialpose moved map -> odom).
  void checkGoalPlacement() {
    if (!goal_ || !active_ || !placed_goal_) return;
    const std::optional<Eigen::Vector3d> again = placed_goal_->placeAgain(io_->tf(), config_.map_frame);
    if (!again || !placed_goal_->movedBeyond(*again, config_.goal_jump_distance, config_.goal_jump_angle)) return;
    const double shift = (again->head<2>() - placed_goal_->placed().head<2>()).norm();
    placed_goal_->setPlaced(*again);
    goal_ = *again;
    if (tracker_->active()) tracker_->relocate(again->head<2>());
    stopAndReplan("the goal's frame moved (" + std::to_string(shift).substr(0, 5) + " m)");
  }

  static std::optional<Eigen::Vector2d> xyOf(const std::optional<ChairPosition>& chair) {
    return chair ? std::optional<Eigen::Vector2d>(chair->xy) : std::nullopt;
  }

  void onControllerState(const ControllerState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ControllerReport report{msg->goal_id, msg->phase, msg->reason, static_cast<int64_t>(msg->path_stamp.toNSec())};
    // Only a "done" is checked against the pose: then wait for it as a goal would.
    const double wait = msg->phase == "done" && tracker_->controllerOnGoal() ? config_.tf_timeout : 0.0;
    endActionGoal(tracker_->onControllerReport(report, ros::Time::now().toSec(), xyOf(chairPosition(wait))));
    // The controller stopped on a jump of the chair's pose while on this planner's latest path.
    if (goal_ && active_ && msg->phase == "stopped" && msg->reason.rfind(kPoseJumpedReason, 0) == 0 &&
        tracker_->controllerOnLatestPath())
      stopAndReplan("the chair's pose jumped");
  }

  /// The action's feedback (the chair's pose, at its stamp) and the tracker's timeouts.
  void onFeedbackTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    checkGoalPlacement();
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
    res.plan = io_->makePlan(*planner_, grid_ ? &*grid_ : nullptr, req);
    return true;
  }

  PathPlannerNodeConfig config_;
  CallbackGuard callbacks_{"path_planner"};
  std::mutex mutex_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::optional<Grid2D> grid_;
  std::optional<Eigen::Vector3d> goal_;
  std::optional<std::vector<Eigen::Vector2d>> active_;
  std::optional<PlacedGoal> placed_goal_;  // goal_ as given, to place it again
  std::unique_ptr<NavigationGoalTracker> tracker_;  // the goal's state; before io_ (refers to it), subscribers: outlives them
  std::unique_ptr<PlannerIo> io_;  // tf, the paths and the status sent
  ros::Subscriber grid_sub_, goal_sub_, controller_sub_;
  ros::ServiceServer plan_srv_;
  std::unique_ptr<MoveBaseServer> action_;
  ros::Timer feedback_timer_;
  ros::Time grid_stamp_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::PathPlannerNodelet, nodelet::Nodelet)
