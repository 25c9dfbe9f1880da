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
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wheelchair_nav/ControllerState.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "wheelchair_nav/planning/astar_planner.hpp"
#include "wheelchair_nav/planning/grid_path_check.hpp"
#include "wheelchair_nav/mapping/grid_reframe.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"
#include "wheelchair_nav/planning/path_headings.hpp"
#include "wheelchair_nav/planning/path_smoother.hpp"
#include "wheelchair_nav/ros/mapping/grid_conversions.hpp"
#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {

struct PathPlannerNodeConfig {
  AStarConfig astar;
  PathSmootherConfig smoother;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double tf_timeout = 0.2;  // s to wait for the chair's pose and a goal's frame
  NavigationGoalConfig goal;  // the move_base action's tolerance and timeouts
  std::string action_name = "move_base";
  double feedback_rate = 5.0;  // Hz: the action's feedback and its timeouts' checks
  double off_map_margin = 1.0;  // m of unknown cells around an off-map start, goal or path point
  int max_grid_cells = 4000000;  // the grid grown for an off-map goal stays within this
};

/// One plan: its outcome and, on success, the smoothed waypoints (map frame).
struct PlanOutcome {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> waypoints;
  double length_m = 0.0, ms = 0.0;
  std::string detail;
};

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

class PathPlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    config_ = readConfigOrFail(getPrivateNodeHandle(), "path_planner", &readConfig);
    astar_ = std::make_unique<AStarPlanner>(config_.astar);
    smoother_ = std::make_unique<PathSmoother>(config_.smoother);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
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
    using diagnostic_msgs::DiagnosticStatus;
    if (!grid_) s.summary(DiagnosticStatus::WARN, "no obstacle map yet: goals cannot be planned");
    else if (last_status_.rfind("failed", 0) == 0) s.summary(DiagnosticStatus::WARN, last_status_);
    else s.summary(DiagnosticStatus::OK, last_status_.empty() ? "waiting for a goal" : last_status_);
    s.add("last status", last_status_);
    s.add("goal active", active_.has_value());
    s.add("action goal active", tracker_ && tracker_->active());
    s.add("plans", plans_);
    s.add("replans", replans_);
    s.add("failures", failures_);
    s.add("obstacle map age [s]", grid_stamp_.isZero() ? -1.0 : (ros::Time::now() - grid_stamp_).toSec());
  }

  static PathPlannerNodeConfig readConfig(const ParamReader& p) {
    PathPlannerNodeConfig c;
    CellTraversability t;
    t.occupied_threshold = p.get("occupied_threshold", t.occupied_threshold);
    t.unknown_is_free = p.get("unknown_is_free", t.unknown_is_free);
    c.astar.traversability = c.smoother.traversability = t;
    c.astar.unknown_cost_factor = p.get("unknown_cost_factor", c.astar.unknown_cost_factor);
    p.require(c.astar.validate());
    c.smoother.bspline = p.get("bspline", c.smoother.bspline);
    c.smoother.waypoint_spacing = p.nonNegative("waypoint_spacing", 0.5);
    p.require(c.smoother.validate());
    c.map_frame = p.nonEmpty("map_frame", c.map_frame);
    c.base_frame = p.nonEmpty("base_frame", c.base_frame);
    ParamReader::requireUniqueFrames({{"map_frame", c.map_frame}, {"base_frame", c.base_frame}});
    c.tf_timeout = p.nonNegative("tf_timeout", c.tf_timeout);
    NavigationGoalConfig& g = c.goal;
    g.goal_tolerance = p.get("goal_tolerance", g.goal_tolerance);
    g.controller_timeout = p.get("controller_timeout", g.controller_timeout);
    g.stopped_timeout = p.get("stopped_timeout", g.stopped_timeout);
    g.pose_timeout = p.get("pose_timeout", g.pose_timeout);
    p.require(g.validate());
    c.action_name = p.nonEmpty("action_name", c.action_name);
    c.feedback_rate = p.positive("feedback_rate", c.feedback_rate);
    c.off_map_margin = p.nonNegative("off_map_margin", c.off_map_margin);
    c.max_grid_cells = p.get("max_grid_cells", c.max_grid_cells);
    if (c.max_grid_cells < 1) p.fail("max_grid_cells", "must be >= 1");
    return c;
  }

  /// Where the chair is, and the stamp of that pose: the plans made from it carry it.
  struct ChairPosition {
    Eigen::Vector2d xy;
    double yaw = 0.0;
    ros::Time stamp;
  };

  /// The chair's latest pose in the map frame, waiting up to `wait` s for one.
  std::optional<ChairPosition> chairPosition(double wait) {
    try {
      const auto t = tf_buffer_->lookupTransform(config_.map_frame, config_.base_frame, ros::Time(0),
                                                 ros::Duration(wait));
      return ChairPosition{Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y),
                           tf2::getYaw(t.transform.rotation), t.header.stamp};
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "path_planner: no pose of the chair (%s -> %s): %s", config_.map_frame.c_str(),
                            config_.base_frame.c_str(), e.what());
      return std::nullopt;
    }
  }

  /// The goal in the map frame (x, y, yaw; yaw NaN for an all-zero quaternion: any heading),
  /// or nothing, with why in *why, when its frame is unknown to tf or its values are not finite.
  std::optional<Eigen::Vector3d> goalInMap(const geometry_msgs::PoseStamped& goal, std::string* why) {
    const auto& q = goal.pose.orientation;
    const bool no_heading = q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0;
    geometry_msgs::PoseStamped in_map = goal;
    if (no_heading) in_map.pose.orientation.w = 1.0;  // a rotation tf can apply; the heading is dropped below
    if (!goal.header.frame_id.empty() && goal.header.frame_id != config_.map_frame) {
      try {
        in_map = tf_buffer_->transform(in_map, config_.map_frame, ros::Duration(config_.tf_timeout));
      } catch (const tf2::TransformException& e) {
        *why = "goal in frame '" + goal.header.frame_id + "' cannot be placed in " + config_.map_frame + ": " + e.what();
        NODELET_ERROR_THROTTLE(1.0, "path_planner: %s", why->c_str());
        return std::nullopt;
      }
    }
    const auto& p = in_map.pose;
    const double yaw = no_heading ? NAN : tf2::getYaw(p.orientation);
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || (!no_heading && !std::isfinite(yaw))) {
      *why = "goal position or orientation is not finite";
      NODELET_ERROR_THROTTLE(1.0, "path_planner: %s", why->c_str());
      return std::nullopt;
    }
    return Eigen::Vector3d(p.position.x, p.position.y, yaw);
  }

  /// The grid to plan or check `points` on: the map itself, or with unknown_is_free the map
  /// grown by unknown cells to reach them (within max_grid_cells).
  Grid2D planningGrid(const std::vector<Eigen::Vector2d>& points) const {
    if (!config_.astar.traversability.unknown_is_free) return *grid_;
    return coveringPoints(*grid_, points, config_.off_map_margin, config_.max_grid_cells);
  }

  PlanOutcome plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
    PlanOutcome out;
    if (!grid_) {
      out.detail = "no obstacle map yet";
      return out;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Grid2D grid = planningGrid({start, goal});
    const AStarResult a = astar_->plan(grid, start, goal);
    out.status = a.status;
    if (a.status == PlanStatus::kSuccess) {
      const SmoothedPath s = smoother_->smooth(grid, a.path);
      out.waypoints = s.waypoints;
      out.length_m = s.length;
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  /// The planned path: every pose faces the next one, the last the goal's heading, or with a
  /// goal of any heading the direction it arrives in (pathHeadings); never a zero quaternion.
  nav_msgs::Path toPath(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                        const ros::Time& stamp) const {
    nav_msgs::Path path;
    path.header.frame_id = config_.map_frame;
    path.header.stamp = stamp;
    const std::vector<double> yaws = pathHeadings(waypoints, final_yaw, start_yaw);
    for (size_t i = 0; i < waypoints.size(); ++i) {
      geometry_msgs::PoseStamped p;
      p.header = path.header;
      p.pose.position.x = waypoints[i].x();
      p.pose.position.y = waypoints[i].y();
      tf2::Quaternion q;
      q.setRPY(0, 0, yaws[i]);
      p.pose.orientation = tf2::toMsg(q);
      path.poses.push_back(p);
    }
    return path;
  }

  /// The controller's copy of a path: the same, but a goal of any heading keeps the waypoints
  /// interface's all-zero last quaternion ("no final heading"), or the chair would turn at the
  /// end to a heading nobody asked for.
  static nav_msgs::Path forController(nav_msgs::Path path, double final_yaw) {
    if (!path.poses.empty() && !std::isfinite(final_yaw)) path.poses.back().pose.orientation = geometry_msgs::Quaternion();
    return path;
  }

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
    last_status_ = status;
    if (status.rfind("failed", 0) == 0) ++failures_;
    else if (status.rfind("replanned", 0) == 0) ++replans_;
    else if (status.rfind("planned", 0) == 0) ++plans_;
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
    const PlanOutcome o = plan(start->xy, goal_->head<2>());
    const ros::Time& stamp = start->stamp;
    if (o.status != PlanStatus::kSuccess) {
      const std::string status = std::string("failed: ") + (o.detail.empty() ? toString(o.status) : o.detail);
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
    char status[160];
    std::snprintf(status, sizeof status, "%s: %zu waypoints, %.2f m, %.1f ms", why, o.waypoints.size(), o.length_m, o.ms);
    NODELET_INFO("path_planner: %s", status);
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

  std::optional<Eigen::Vector2d> chairXY(double wait) {
    const std::optional<ChairPosition> chair = chairPosition(wait);
    return chair ? std::optional<Eigen::Vector2d>(chair->xy) : std::nullopt;
  }

  void onControllerState(const ControllerState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ControllerReport report{msg->goal_id, msg->phase, msg->reason};
    // Only a "done" is checked against the pose: then wait for it as a goal would.
    const double wait = msg->phase == "done" && tracker_->controllerOnGoal() ? config_.tf_timeout : 0.0;
    endActionGoal(tracker_->onControllerReport(report, ros::Time::now().toSec(), chairXY(wait)));
  }

  /// The action's feedback (the chair's pose, at its stamp) and the tracker's timeouts.
  void onFeedbackTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!action_->isActive()) return;
    const std::optional<ChairPosition> chair = chairPosition(0.0);
    if (chair) {
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position.header.frame_id = config_.map_frame;
      feedback.base_position.header.stamp = chair->stamp;
      feedback.base_position.pose.position.x = chair->xy.x();
      feedback.base_position.pose.position.y = chair->xy.y();
      tf2::Quaternion q;
      q.setRPY(0, 0, chair->yaw);
      feedback.base_position.pose.orientation = tf2::toMsg(q);
      action_->publishFeedback(feedback);
    }
    endActionGoal(tracker_->update(ros::Time::now().toSec(),
                                   chair ? std::optional<Eigen::Vector2d>(chair->xy) : std::nullopt));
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
    const Eigen::Vector2d& here = chair->xy;
    size_t nearest = 0;
    for (size_t i = 1; i < active_->size(); ++i)
      if (((*active_)[i] - here).norm() < ((*active_)[nearest] - here).norm()) nearest = i;
    std::vector<Eigen::Vector2d> rest(active_->begin() + static_cast<long>(nearest), active_->end());
    if (rest.size() >= 2 && !pathIsFree(planningGrid(rest), config_.astar.traversability, rest))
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
    const PlanOutcome o = plan(start->xy, goal->head<2>());
    if (o.status == PlanStatus::kSuccess) res.plan = toPath(o.waypoints, (*goal)[2], start->yaw, start->stamp);
    else res.plan.header.frame_id = config_.map_frame;
    NODELET_INFO("path_planner: make_plan: %s", toString(o.status));
    return true;
  }

  PathPlannerNodeConfig config_;
  std::mutex mutex_;
  std::unique_ptr<AStarPlanner> astar_;
  std::unique_ptr<PathSmoother> smoother_;
  std::optional<Grid2D> grid_;
  std::optional<Eigen::Vector3d> goal_;
  std::optional<std::vector<Eigen::Vector2d>> active_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher waypoints_pub_, path_pub_, status_pub_;
  ros::Subscriber grid_sub_, goal_sub_, controller_sub_;
  ros::ServiceServer plan_srv_;
  std::unique_ptr<NavigationGoalTracker> tracker_;  // the action goal's state, against the controller's reports
  std::unique_ptr<MoveBaseServer> action_;
  ros::Timer feedback_timer_;
  std::string last_status_;
  size_t plans_ = 0, replans_ = 0, failures_ = 0;
  ros::Time grid_stamp_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::PathPlannerNodelet, nodelet::Nodelet)
