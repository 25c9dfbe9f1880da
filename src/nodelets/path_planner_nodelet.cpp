// Global planning (paper V-C): A* on the inflated obstacle grid, then OMPL's PathSimplifier
// (shortcuts and B-spline) under the same grid check, so the smoothed path stays free. Goals
// come from rviz's 2D Nav Goal (move_base_simple/goal); ~make_plan (nav_msgs/GetPlan) plans
// without driving. The waypoints go to the base controller; when new obstacles cut the
// current path it replans from where the chair is. A goal that cannot be planned gives a clear
// status (planner/status), a log line and no motion.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "wheelchair_nav/core/astar_planner.hpp"
#include "wheelchair_nav/core/grid_path_check.hpp"
#include "wheelchair_nav/core/path_smoother.hpp"
#include "wheelchair_nav/ros/grid_conversions.hpp"
#include "wheelchair_nav/ros/nodelet_diagnostics.hpp"
#include "wheelchair_nav/ros/param_reader.hpp"

namespace wheelchair_nav {

struct PathPlannerNodeConfig {
  AStarConfig astar;
  PathSmootherConfig smoother;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double tf_timeout = 0.2;  // s to wait for the chair's pose and a goal's frame
};

/// One plan: its outcome and, on success, the smoothed waypoints (map frame).
struct PlanOutcome {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> waypoints;
  double length_m = 0.0, ms = 0.0;
  std::string detail;
};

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
    grid_sub_ = nh.subscribe("obstacle_map/inflated", 1, &PathPlannerNodelet::onGrid, this);
    goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &PathPlannerNodelet::onGoal, this);
    plan_srv_ = getPrivateNodeHandle().advertiseService("make_plan", &PathPlannerNodelet::onMakePlan, this);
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
    return c;
  }

  /// Where the chair is, and the stamp of that pose: the plans made from it carry it.
  struct ChairPosition {
    Eigen::Vector2d xy;
    ros::Time stamp;
  };

  std::optional<ChairPosition> chairPosition() {
    try {
      const auto t = tf_buffer_->lookupTransform(config_.map_frame, config_.base_frame, ros::Time(0),
                                                 ros::Duration(config_.tf_timeout));
      return ChairPosition{Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y), t.header.stamp};
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(2.0, "path_planner: no pose of the chair (%s -> %s): %s", config_.map_frame.c_str(),
                            config_.base_frame.c_str(), e.what());
      return std::nullopt;
    }
  }

  /// The goal in the map frame (x, y, yaw), or nothing when its frame is unknown.
  std::optional<Eigen::Vector3d> goalInMap(const geometry_msgs::PoseStamped& goal) {
    geometry_msgs::PoseStamped in_map = goal;
    if (!goal.header.frame_id.empty() && goal.header.frame_id != config_.map_frame) {
      try {
        in_map = tf_buffer_->transform(goal, config_.map_frame, ros::Duration(config_.tf_timeout));
      } catch (const tf2::TransformException& e) {
        NODELET_ERROR("path_planner: goal in frame '%s' cannot be placed in %s: %s", goal.header.frame_id.c_str(),
                      config_.map_frame.c_str(), e.what());
        return std::nullopt;
      }
    }
    const auto& p = in_map.pose;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y)) return std::nullopt;
    const bool no_heading = p.orientation.x == 0 && p.orientation.y == 0 && p.orientation.z == 0 && p.orientation.w == 0;
    return Eigen::Vector3d(p.position.x, p.position.y, no_heading ? NAN : tf2::getYaw(p.orientation));
  }

  PlanOutcome plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
    PlanOutcome out;
    if (!grid_) {
      out.detail = "no obstacle map yet";
      return out;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const AStarResult a = astar_->plan(*grid_, start, goal);
    out.status = a.status;
    if (a.status == PlanStatus::kSuccess) {
      const SmoothedPath s = smoother_->smooth(*grid_, a.path);
      out.waypoints = s.waypoints;
      out.length_m = s.length;
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  nav_msgs::Path toPath(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, const ros::Time& stamp) const {
    nav_msgs::Path path;
    path.header.frame_id = config_.map_frame;
    path.header.stamp = stamp;
    for (const Eigen::Vector2d& w : waypoints) {
      geometry_msgs::PoseStamped p;
      p.header = path.header;
      p.pose.position.x = w.x();
      p.pose.position.y = w.y();
      p.pose.orientation.w = 0.0;  // all-zero quaternion: no heading required there
      path.poses.push_back(p);
    }
    if (!path.poses.empty() && std::isfinite(final_yaw)) {
      tf2::Quaternion q;
      q.setRPY(0, 0, final_yaw);
      path.poses.back().pose.orientation = tf2::toMsg(q);
    }
    return path;
  }

  void report(const std::string& status) {
    last_status_ = status;
    if (status.rfind("failed", 0) == 0) ++failures_;
    else if (status.rfind("replanned", 0) == 0) ++replans_;
    else ++plans_;
    std_msgs::String msg;
    msg.data = status;
    status_pub_.publish(msg);
  }

  /// Plans from the chair to the goal and drives it, or stops the chair with a clear status.
  /// The outputs carry the stamp of the chair's pose the plan starts from.
  void planAndDrive(const char* why) {
    const std::optional<ChairPosition> start = chairPosition();
    if (!start) {
      report("failed: no pose of the chair");
      return;
    }
    const PlanOutcome o = plan(start->xy, goal_->head<2>());
    const ros::Time& stamp = start->stamp;
    if (o.status != PlanStatus::kSuccess) {
      const std::string status = std::string("failed: ") + (o.detail.empty() ? toString(o.status) : o.detail);
      NODELET_ERROR("path_planner: goal (%.2f, %.2f) %s; the chair stays where it is", goal_->x(), goal_->y(),
                    status.c_str());
      report(status);
      waypoints_pub_.publish(toPath({}, NAN, stamp));  // an empty path cancels: no motion
      path_pub_.publish(toPath({}, NAN, stamp));
      active_.reset();
      goal_.reset();
      return;
    }
    active_ = o.waypoints;
    const nav_msgs::Path path = toPath(o.waypoints, (*goal_)[2], stamp);
    waypoints_pub_.publish(path);
    path_pub_.publish(path);
    char status[160];
    std::snprintf(status, sizeof status, "%s: %zu waypoints, %.2f m, %.1f ms", why, o.waypoints.size(), o.length_m, o.ms);
    NODELET_INFO("path_planner: %s", status);
    report(status);
  }

  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<Eigen::Vector3d> goal = goalInMap(*msg);
    if (!goal) {
      report("failed: goal not usable (frame or values)");
      waypoints_pub_.publish(toPath({}, NAN, msg->header.stamp));
      return;
    }
    goal_ = goal;
    planAndDrive("planned");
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
    const std::optional<ChairPosition> chair = chairPosition();
    if (!chair) return;
    const Eigen::Vector2d& here = chair->xy;
    size_t nearest = 0;
    for (size_t i = 1; i < active_->size(); ++i)
      if (((*active_)[i] - here).norm() < ((*active_)[nearest] - here).norm()) nearest = i;
    std::vector<Eigen::Vector2d> rest(active_->begin() + static_cast<long>(nearest), active_->end());
    if (rest.size() >= 2 && !pathIsFree(*grid_, config_.astar.traversability, rest)) planAndDrive("replanned (new obstacle on the path)");
  }

  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<Eigen::Vector3d> goal = goalInMap(req.goal);
    std::optional<ChairPosition> start;
    if (req.start.header.frame_id.empty()) start = chairPosition();
    else if (const auto s = goalInMap(req.start)) start = ChairPosition{s->head<2>(), req.start.header.stamp};
    if (!goal || !start) return true;  // an empty plan: failure
    const PlanOutcome o = plan(start->xy, goal->head<2>());
    if (o.status == PlanStatus::kSuccess) res.plan = toPath(o.waypoints, (*goal)[2], start->stamp);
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
  ros::Subscriber grid_sub_, goal_sub_;
  ros::ServiceServer plan_srv_;
  std::string last_status_;
  size_t plans_ = 0, replans_ = 0, failures_ = 0;
  ros::Time grid_stamp_;
  std::unique_ptr<NodeletDiagnostics> diagnostics_;
};

}  // namespace wheelchair_nav

PLUGINLIB_EXPORT_CLASS(wheelchair_nav::PathPlannerNodelet, nodelet::Nodelet)
