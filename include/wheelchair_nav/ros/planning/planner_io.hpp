#pragma once
// What the path planner nodelet reads and sends through ROS: the chair's pose and the goals'
// placement from tf, the paths to the controller (waypoints, latched) and to rviz
// (planned_path), its status line (planner/status). The nodelet keeps the goal's state.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/planning/global_planner.hpp"
#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"
#include "wheelchair_nav/planning/path_stamp_sequence.hpp"
#include "wheelchair_nav/ros/common/tf_listening.hpp"
#include "wheelchair_nav/ros/planning/path_messages.hpp"

namespace wheelchair_nav {

class PlannerIo {
 public:
  /// `tracker` counts every path sent to the controller; it outlives this.
  PlannerIo(ros::NodeHandle& nh, const PathPlannerNodeConfig& config, NavigationGoalTracker& tracker);

  /// The chair's latest pose in the map frame, waiting up to `wait` s for one; none older than
  /// pose_timeout by the one freshness rule (a static chain, stamp 0, is always current).
  std::optional<StampedPlanarPose> chairPosition(double wait) const;
  /// The goal in the map frame (goalInFrame), or nothing (logged, why in *why).
  std::optional<Eigen::Vector3d> goalInMap(const geometry_msgs::PoseStamped& goal, std::string* why) const;
  nav_msgs::Path toPath(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw,
                        const ros::Time& stamp) const;

  /// A plan to the controller and to planned_path; `stamp`: the start pose's (1 ns after the
  /// last path's if not later: the stamp is the path's id, never repeated; PathStampSequence).
  void sendPlan(const std::vector<Eigen::Vector2d>& waypoints, double final_yaw, double start_yaw, const ros::Time& stamp);
  /// An empty path, stamped 1 ns after the last path (now if none or the clock went back; a
  /// stop is never refused, its stamp only makes it another path): the controller cancels.
  void sendStop();
  void report(const std::string& status);
  /// ~make_plan: from req.start (none: the chair) to req.goal, nothing driven; an empty plan
  /// when either cannot be placed or planning fails.
  nav_msgs::Path makePlan(GlobalPlanner& planner, const Grid2D* grid, const nav_msgs::GetPlan::Request& req) const;
  const PlannerStatusLog& status() const { return status_; }
  const tf2_ros::Buffer& tf() const { return tf_->buffer; }

 private:
  /// Every path to the controller goes here: the controller numbers them all, and the action's
  /// tracker counts them to know which controller_state is about its goal.
  void sendToController(const nav_msgs::Path& path);
  /// The next path's stamp (a plan's from its start pose's `pose`, a stop's without): WARNs
  /// when the clock went back and the stamps start again from now.
  ros::Time nextStamp(const std::optional<ros::Time>& pose);

  const PathPlannerNodeConfig& config_;
  NavigationGoalTracker& tracker_;
  std::unique_ptr<TfListening> tf_;  // the one tf2 buffer
  ros::Publisher waypoints_pub_, path_pub_, status_pub_;
  PlannerStatusLog status_;
  PathStampSequence stamps_;  // of the paths sent
};

}  // namespace wheelchair_nav
