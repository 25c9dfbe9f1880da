#include "wheelchair_nav/ros/planning/planner_io.hpp"

#include <std_msgs/String.h>

#include <cmath>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

PlannerIo::PlannerIo(ros::NodeHandle& nh, const PathPlannerNodeConfig& config, NavigationGoalTracker& tracker)
    : config_(config), tracker_(tracker), tf_(std::make_unique<TfListening>(nh)) {
  waypoints_pub_ = nh.advertise<nav_msgs::Path>("waypoints", 1, true);
  path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
  status_pub_ = nh.advertise<std_msgs::String>("planner/status", 1, true);
}

std::optional<StampedPlanarPose> PlannerIo::chairPosition(double wait) const {
  std::string why;
  std::optional<StampedPlanarPose> chair = latestPlanarPose(tf_->buffer, config_.map_frame, config_.base_frame, wait, &why);
  const StampFreshness rule{config_.goal.pose_timeout, StampFreshness().future_tolerance};
  const double now = ros::Time::now().toSec();
  if (chair && !chair->stamp.isZero() && !isFresh(now, chair->stamp.toSec(), rule)) {
    why = "the latest is stamped " + std::to_string(now - chair->stamp.toSec()) + " s before now (pose_timeout " +
          std::to_string(config_.goal.pose_timeout) + " s)";
    chair.reset();
  }
  if (!chair)
    ROS_WARN_THROTTLE(2.0, "path_planner: no pose of the chair (%s -> %s): %s", config_.map_frame.c_str(),
                      config_.base_frame.c_str(), why.c_str());
  return chair;
}

std::optional<Eigen::Vector3d> PlannerIo::goalInMap(const geometry_msgs::PoseStamped& goal, std::string* why) const {
  const std::optional<Eigen::Vector3d> in_map = goalInFrame(tf_->buffer, goal, config_.map_frame, config_.tf_timeout, why);
  if (!in_map) ROS_ERROR_THROTTLE(1.0, "path_planner: %s", why->c_str());
  return in_map;
}

nav_msgs::Path PlannerIo::toPath(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                                 const ros::Time& stamp) const {
  return toPathMsg(waypoints, final_yaw, start_yaw, stamp, config_.map_frame);
}

void PlannerIo::sendPlan(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                         const ros::Time& stamp) {
  const nav_msgs::Path path = toPath(waypoints, final_yaw, start_yaw, nextStamp(stamp));
  sendToController(forController(path, final_yaw));
  path_pub_.publish(path);
}

void PlannerIo::sendStop() {
  const nav_msgs::Path empty = toPath({}, NAN, 0.0, nextStamp(std::nullopt));
  sendToController(empty);
  path_pub_.publish(empty);
}

void PlannerIo::report(const std::string& status) {
  status_.add(status);
  std_msgs::String msg;
  msg.data = status;
  status_pub_.publish(msg);
}

nav_msgs::Path PlannerIo::makePlan(GlobalPlanner& planner, const Grid2D* grid, const nav_msgs::GetPlan::Request& req) const {
  std::string why;
  const std::optional<Eigen::Vector3d> goal = goalInMap(req.goal, &why);
  std::optional<StampedPlanarPose> start;
  if (req.start.header.frame_id.empty()) start = chairPosition(config_.tf_timeout);
  else if (const auto s = goalInMap(req.start, &why)) start = StampedPlanarPose{s->head<2>(), (*s)[2], req.start.header.stamp};
  nav_msgs::Path plan;
  plan.header.frame_id = config_.map_frame;
  if (!goal || !start) return plan;  // an empty plan: failure
  const PlanOutcome o = planner.plan(grid, start->xy, goal->head<2>());
  if (o.status == PlanStatus::kSuccess) plan = toPath(o.waypoints, (*goal)[2], start->yaw, start->stamp);
  ROS_INFO("path_planner: make_plan: %s", toString(o.status));
  return plan;
}

void PlannerIo::sendToController(const nav_msgs::Path& path) {
  waypoints_pub_.publish(path);
  tracker_.pathSent(ros::Time::now().toSec(), static_cast<int64_t>(path.header.stamp.toNSec()));  // exact: the id
}

ros::Time PlannerIo::nextStamp(const std::optional<ros::Time>& pose) {
  const int64_t last = stamps_.last();
  const auto now = static_cast<int64_t>(ros::Time::now().toNSec());
  const int64_t next = pose ? stamps_.plan(static_cast<int64_t>(pose->toNSec()), now) : stamps_.stop(now);
  if (stamps_.restarted())
    ROS_WARN("path_planner: the clock went back %.3f s (a bag loop, a restarted simulator?): the paths' stamps start "
             "again from now", 1e-9 * static_cast<double>(last - now));
  ros::Time stamp;
  stamp.fromNSec(static_cast<uint64_t>(next));
  return stamp;
}

}  // namespace wheelchair_nav
