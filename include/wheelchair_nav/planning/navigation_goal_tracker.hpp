#pragma once
// The life of one navigation goal (the move_base action) between the planner and the base
// controller, without ROS. The planner sends paths on `waypoints`; the controller numbers every
// path it receives (ControllerState.goal_id counts them) and reports its phase. Counting the
// paths sent against the numbers reported tells which report is about the goal's latest path
// (a report still about an earlier one, in flight, says nothing about it), and the path's id,
// its stamp, echoed in the report, tells the planner's paths from others on the topic (a
// user's, a test's) and from a replay a restarted controller refused; from those the
// tracker decides when the goal succeeded, the controller done within goal_tolerance of it,
// or must be aborted, and why.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace wheelchair_nav {

struct NavigationGoalConfig {
  double goal_tolerance = 0.25;     ///< m: the controller done this near the goal: succeeded
  double controller_timeout = 2.0;  ///< s: a path not taken by the controller in this time: aborted
  double stopped_timeout = 20.0;    ///< s: the controller stopped (obstacle, stale pose) this long: aborted
  /// s without the chair's pose: aborted; the planner plans from no older pose. Below the
  /// controller's max_path_age (2 s) by planning's time: the path carries the pose's stamp.
  double pose_timeout = 1.0;
  /// "" when valid, else "name: why".
  std::string validate() const;
};

/// One ControllerState message, as far as the tracker needs it.
struct ControllerReport {
  uint32_t goal_id = 0;  ///< paths the controller has received so far
  std::string phase;     ///< idle | rotating | translating | final_rotation | done | stopped
  std::string reason;    ///< why it stopped or dropped the path
  /// The stamp (id) of the path it is about, in exact ns (a double at wall time, ~1.7e9 s,
  /// cannot tell stamps 1 ns apart); 0: unknown.
  int64_t path_stamp_ns = 0;
};

enum class GoalVerdict {
  kNone,       ///< no goal (none given, or it was cleared)
  kActive,     ///< being driven
  kSucceeded,  ///< the controller reached it; text() says how near
  kAborted,    ///< given up; text() says why
};

class NavigationGoalTracker {
 public:
  /// Throws std::invalid_argument with config.validate()'s message.
  explicit NavigationGoalTracker(const NavigationGoalConfig& config);

  /// Starts on `goal` (x, y in the planner's frame) at time `now` [s]; any previous goal is
  /// forgotten. Aborted at once when the controller has never reported: nothing would drive it.
  GoalVerdict start(const Eigen::Vector2d& goal, double now);
  /// Every path sent to the controller, the goal's or any other (a stop, a goal from another
  /// source), since the controller numbers them all. With a goal active it is the goal's path.
  /// `path_stamp_ns`: the path's header.stamp in ns, its id (0: none, counted only).
  void pathSent(double now, int64_t path_stamp_ns = 0);
  /// A controller report; `chair` is where the chair is now (nothing: unknown).
  GoalVerdict onControllerReport(const ControllerReport& report, double now,
                                 const std::optional<Eigen::Vector2d>& chair);
  /// The goal's (re)plan failed: aborted with `why`.
  GoalVerdict planFailed(const std::string& why);
  /// Called periodically with the chair's position (nothing: unavailable): the timeouts.
  GoalVerdict update(double now, const std::optional<Eigen::Vector2d>& chair);
  /// The goal ended elsewhere (cancelled, preempted): no goal.
  void clear();
  /// The goal is elsewhere in the planner's frame now (its own frame moved: initialpose).
  void relocate(const Eigen::Vector2d& goal) { goal_ = goal; }

  GoalVerdict verdict() const { return verdict_; }
  bool active() const { return verdict_ == GoalVerdict::kActive; }
  /// How the goal succeeded or why it was aborted ("" while active).
  const std::string& text() const { return text_; }
  const Eigen::Vector2d& goal() const { return goal_; }
  /// The controller's latest report was about the goal's latest path.
  bool controllerOnGoal() const { return active() && path_sent_ && controllerOnLatestPath(); }
  bool controllerHeard() const { return last_goal_id_.has_value(); }
  /// The controller's latest report was about the latest path sent, whoever's goal it was.
  bool controllerOnLatestPath() const {
    return controllerHeard() && unacknowledged_ == 0 && (sent_stamp_ns_ == 0 || reported_stamp_ns_ == sent_stamp_ns_);
  }

 private:
  GoalVerdict abort(const std::string& why);
  GoalVerdict succeed(const std::string& how);
  /// The goal's end (or none): the verdict and its text, nothing sent or stopped any more.
  GoalVerdict end(GoalVerdict verdict, const std::string& text);

  NavigationGoalConfig config_;
  std::optional<uint32_t> last_goal_id_;  ///< the controller's count in its latest report
  uint32_t unacknowledged_ = 0;           ///< paths sent that no report has counted yet
  int64_t sent_stamp_ns_ = 0, reported_stamp_ns_ = 0;  ///< the latest path's id, the latest report's
  GoalVerdict verdict_ = GoalVerdict::kNone;
  std::string text_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  bool path_sent_ = false;  ///< a path for the goal went out
  double path_sent_at_ = 0.0, pose_seen_at_ = 0.0;
  std::optional<double> stopped_since_;  ///< the controller reports "stopped" on the goal's path
  std::string stopped_reason_;
};

}  // namespace wheelchair_nav
