#pragma once
// The base controller's safety policy, for the person on board: no fresh pose, no driving; no
// fresh view ahead, no driving forward; something close ahead holds forward motion until a new
// goal (the Kinect is blind nearer than 0.5 m, so "no longer seen" does not mean "gone"); and a
// clock that stands still (a paused simulator or bag) gets a zero command. ROS-free: stamps and
// clocks in seconds; the caller says what it saw, the supervisor says go, stop or hold, and why.
#include <limits>
#include <optional>
#include <string>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

struct SafetySupervisorConfig {
  double pose_timeout = 0.5;      ///< s: an older pose is stale: stop
  bool watch_obstacles = false;   ///< an obstacle camera is watched (the obstacle stop is on)
  double obstacle_timeout = 0.5;  ///< s: an older obstacle view stops forward motion
  double stop_distance = 0.65;    ///< m ahead of the footprint: nearer holds forward motion
  double clock_timeout = 0.5;     ///< s of wall time with ROS time standing still: a zero command
  /// s: a pose or obstacle view stamped further ahead of the clock is stale (stamp_freshness.hpp,
  /// whose default and reason this is)
  double future_tolerance = 0.2;
  /// Empty when valid, else "name: why".
  std::string validate() const;
};

enum class SafetyAction {
  kGo,
  kStop,  ///< stop now; driving resumes by itself when the cause is gone
  kHold,  ///< forward motion stays stopped until a new goal (turning in place stays allowed)
};

struct SafetyVerdict {
  SafetyAction action = SafetyAction::kGo;
  std::string reason;  ///< why not kGo: "stale pose", "obstacle 0.52 m ahead (held until a new goal)", ...
  bool go() const { return action == SafetyAction::kGo; }
};

class SafetySupervisor {
 public:
  explicit SafetySupervisor(const SafetySupervisorConfig& config);

  /// At a control tick at `now`: the pose's stamp (none: no pose). kStop "stale pose" when
  /// older than pose_timeout (or none), "stale pose: stamped 5.00 s in the future" when ahead by
  /// more than future_tolerance, else kStop "non-finite pose" unless `pose_finite`.
  SafetyVerdict checkPose(double now, std::optional<double> pose_stamp, bool pose_finite);
  bool poseStale() const { return pose_stale_; }
  /// Whether the last checkPose() changed poseStale().
  bool poseStaleChanged() const { return pose_stale_changed_; }
  /// s, of the last pose seen at the tick it was seen (-1: none yet).
  double poseAge() const { return pose_age_; }

  /// The obstacle camera saw the nearest obstacle ahead `distance` m from the footprint
  /// (+infinity: nothing) in a view stamped `stamp`.
  void observeObstacle(double stamp, double distance);
  /// A cloud arrived that is no view (`why`: blind, frozen): the last view ages on, and the
  /// stale reason says why no newer one counted.
  void refuseObstacleView(const std::string& why) { refused_view_ = why; }
  /// Before driving forward at `now`: kStop "stale obstacle camera" without a view newer than
  /// obstacle_timeout (or with one stamped ahead beyond future_tolerance), kHold when something
  /// is within stop_distance (until newGoal()).
  SafetyVerdict checkForward(double now);
  /// A new goal: the planner has seen the obstacle; the hold ends.
  void newGoal() { hold_reason_.clear(); }
  double obstacleDistance() const { return obstacle_distance_; }
  /// s since the last obstacle view at `now` (-1: none yet).
  double obstacleAge(double now) const { return obstacle_stamp_ == 0.0 ? -1.0 : now - obstacle_stamp_; }

  enum class ClockEvent { kNone, kPaused, kResumed };
  /// Polled on a wall timer with ROS time `ros_now` (0: no clock yet) and wall time `wall_now`:
  /// kPaused once when ROS time stood still longer than clock_timeout (send a zero command),
  /// kResumed when it runs again.
  ClockEvent watchClock(double ros_now, double wall_now);
  /// s (wall) the clock stood still the last time.
  double clockPause() const { return clock_pause_s_; }
  /// "the clock stood still for 3.0 s (wall): a zero velocity was sent" within 3 s of ROS time
  /// after it ran again, else "".
  std::string recentClockPause(double ros_now) const;

 private:
  SafetySupervisorConfig config_;
  bool pose_stale_ = true, pose_stale_changed_ = false;
  double pose_age_ = -1.0;
  double obstacle_distance_ = std::numeric_limits<double>::infinity();
  double obstacle_stamp_ = 0.0;  // 0: none yet
  std::string hold_reason_;      // why forward motion stays stopped until a new goal
  std::string refused_view_;     // why the last cloud was no view ("" when it was one)
  double clock_seen_ = 0.0, clock_seen_wall_ = 0.0, clock_resumed_ = 0.0;
  bool clock_paused_ = false;
  double clock_pause_s_ = 0.0;
};

}  // namespace wheelchair_nav
