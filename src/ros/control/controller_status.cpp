#include "wheelchair_nav/ros/control/controller_status.hpp"

#include <utility>

#include "wheelchair_nav/ControllerState.h"

namespace wheelchair_nav {

ControllerStatus::ControllerStatus(ros::NodeHandle& nh, std::string pose_source, bool watch_obstacles)
    : pub_(nh.advertise<ControllerState>("controller_state", 10, true)),
      pose_source_(std::move(pose_source)),
      watch_obstacles_(watch_obstacles) {}

void ControllerStatus::publish(const ros::Time& stamp, const RotateTranslateController& controller,
                               const SafetySupervisor& safety, const ControllerGoal& goal) {
  ControllerState state;
  state.header.stamp = stamp;
  const ControllerPhase phase = controller.phase();
  const bool active = phase != ControllerPhase::kIdle && phase != ControllerPhase::kDone;
  state.phase = active && !goal.reason.empty() ? "stopped" : toString(phase);
  state.reason = goal.reason;
  state.goal_id = goal.count;
  state.path_stamp = goal.path_stamp;
  state.waypoint_index = controller.waypointIndex();
  state.waypoint_count = controller.waypointCount();
  state.pose_stale = safety.poseStale();
  pub_.publish(state);
  last_phase_ = state.phase;
  last_reason_ = state.reason;
  last_publish_ = stamp;
  last_index_ = controller.waypointIndex();
}

void ControllerStatus::diagnose(diagnostic_updater::DiagnosticStatusWrapper& s, const SafetySupervisor& safety,
                                const ControllerGoal& goal, double now) const {
  using diagnostic_msgs::DiagnosticStatus;
  if (last_phase_ == "stopped" && last_reason_.rfind("stale pose", 0) == 0)
    s.summary(DiagnosticStatus::ERROR, "stopped: " + last_reason_);
  else if (last_phase_ == "stopped") s.summary(DiagnosticStatus::WARN, "stopped: " + last_reason_);
  else if (safety.poseStale()) s.summary(DiagnosticStatus::WARN, "idle, pose stale: a goal would not be driven");
  else if (const std::string pause = safety.recentClockPause(now); !pause.empty()) s.summary(DiagnosticStatus::WARN, pause);
  else s.summary(DiagnosticStatus::OK, last_phase_);
  s.add("phase", last_phase_);
  s.add("reason", last_reason_);
  s.add("goal id", goal.count);
  s.add("pose source", pose_source_);
  s.add("pose age [s]", safety.poseAge());
  s.add("pose stale", safety.poseStale());
  if (watch_obstacles_) {
    s.add("obstacle ahead [m]", safety.obstacleDistance());
    s.add("obstacle cloud age [s]", safety.obstacleAge(now));
  }
}

}  // namespace wheelchair_nav
