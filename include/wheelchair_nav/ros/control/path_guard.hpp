#pragma once
// What the base controller checks of the path it drives, beside the pose's freshness: a new
// path's age (pathAgeProblem: none from before the controller started, none too old or from
// the future), and, while it drives one, whether its pose or the transform the path was
// converted into the pose frame with jumped (PoseJumpDetector): then the converted waypoints
// lead somewhere else, and the chair stops until a new path comes.
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "wheelchair_nav/control/path_age_check.hpp"
#include "wheelchair_nav/control/pose_jump_detector.hpp"
#include "wheelchair_nav/control/rotate_translate_controller.hpp"

namespace wheelchair_nav {

class PathGuard {
 public:
  /// `pose_frame`: the controller's; `started`: when it started (paths from before are refused),
  /// 0 when the clock does not run yet (sim time): then the first non-zero watchClock().
  PathGuard(const PathAgeConfig& age, const PoseJumpDetector& detector, std::string pose_frame, const ros::Time& started)
      : age_(age), detector_(detector), pose_frame_(std::move(pose_frame)), started_(started) {}

  /// Every control tick and before accept(): "" or a warning that time went back by more than
  /// the future tolerance (a bag loop, a simulator restart): the start is then now, else every
  /// later path would be "stamped before the controller started".
  std::string watchClock(const ros::Time& now);
  /// The path's waypoints in the pose frame (waypointsInFrame, waiting up to
  /// `transform_timeout` s), or none with why in *refused: too old, from before the start, ahead
  /// (pathAgeProblem), not convertible. An empty path (a stop) is never refused.
  std::vector<Waypoint> accept(const nav_msgs::Path& path, const ros::Time& now, const tf2_ros::Buffer& tf,
                               double transform_timeout, std::string* refused) const;
  /// `path` is driven from now on (its waypoints converted with tf's latest transform).
  void driving(const nav_msgs::Path& path, const tf2_ros::Buffer& tf);
  /// Once per control tick while a path is driven: "" or why the pose (at `stamp`) or the
  /// path's transform jumped; a jump holds until the next driving().
  const std::string& check(const Pose2D& pose, const ros::Time& stamp, const tf2_ros::Buffer& tf);
  /// How far [s] the pose's stamp went back at the last check() (0: it did not), for a warning.
  double timeWentBack() const { return went_back_; }

 private:
  PathAgeConfig age_;
  PoseJumpDetector detector_;
  std::string pose_frame_, path_frame_;  // path_frame_ "": no transform (the pose frame)
  ros::Time started_;
  std::string jumped_;
  double went_back_ = 0.0;
};

}  // namespace wheelchair_nav
