#pragma once
// What the base controller says of itself: `controller_state` (latched, on every change and at
// 1 Hz) and its /diagnostics status, from the controller, the safety supervisor and why it
// stopped. The state as last published is what the diagnostics report.
#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <ros/ros.h>

#include <string>

#include "wheelchair_nav/control/rotate_translate_controller.hpp"
#include "wheelchair_nav/control/safety_supervisor.hpp"

namespace wheelchair_nav {

/// The goal the controller holds: its count and id (the path's stamp), and why it is stopped.
struct ControllerGoal {
  uint32_t count = 0;      ///< goals (paths) received so far
  ros::Time path_stamp;    ///< the last path's, taken or refused: its id
  std::string reason;      ///< why the chair is stopped ("" when driving)
};

class ControllerStatus {
 public:
  /// `pose_source`: "pose_frame -> base_frame"; `watch_obstacles`: the obstacle stop is on.
  ControllerStatus(ros::NodeHandle& nh, std::string pose_source, bool watch_obstacles);

  void publish(const ros::Time& stamp, const RotateTranslateController& controller, const SafetySupervisor& safety,
               const ControllerGoal& goal);
  /// A stop for the person's safety is an ERROR (stale pose) or a WARN (obstacle, blind camera).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s, const SafetySupervisor& safety,
                const ControllerGoal& goal, double now) const;

  const ros::Time& lastPublished() const { return last_publish_; }
  size_t lastWaypointIndex() const { return last_index_; }

 private:
  ros::Publisher pub_;
  std::string pose_source_;
  bool watch_obstacles_;
  std::string last_phase_ = "idle", last_reason_;
  ros::Time last_publish_;
  size_t last_index_ = 0;
};

}  // namespace wheelchair_nav
