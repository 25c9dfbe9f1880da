#include "wheelchair_nav/planning/navigation_goal_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string format(const char* fmt, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}
}  // namespace

std::string NavigationGoalConfig::validate() const {
  std::ostringstream why;
  const auto check = [&why](double value, const char* name) {
    if (!positive(value) && why.tellp() == 0) why << name << ": must be finite and > 0, got " << value;
  };
  check(goal_tolerance, "goal_tolerance");
  check(controller_timeout, "controller_timeout");
  check(stopped_timeout, "stopped_timeout");
  check(pose_timeout, "pose_timeout");
  return why.str();
}

NavigationGoalTracker::NavigationGoalTracker(const NavigationGoalConfig& config) : config_(config) {
  const std::string problem = config_.validate();
  if (!problem.empty()) throw std::invalid_argument("NavigationGoalConfig: " + problem);
}

GoalVerdict NavigationGoalTracker::start(const Eigen::Vector2d& goal, double now) {
  verdict_ = GoalVerdict::kActive;
  text_.clear();
  goal_ = goal;
  path_sent_ = false;
  path_sent_at_ = pose_seen_at_ = now;
  stopped_since_.reset();
  if (!goal.allFinite()) return abort("the goal is not finite");
  if (!controllerHeard()) return abort("no controller_state from the base controller yet: is it running?");
  return verdict_;
}

void NavigationGoalTracker::pathSent(double now, int64_t path_stamp_ns) {
  ++unacknowledged_;
  sent_stamp_ns_ = path_stamp_ns;
  if (!active()) return;
  path_sent_ = true;
  path_sent_at_ = now;
  stopped_since_.reset();
}

GoalVerdict NavigationGoalTracker::onControllerReport(const ControllerReport& report, double now,
                                                      const std::optional<Eigen::Vector2d>& chair) {
  if (last_goal_id_ && report.goal_id < *last_goal_id_) {
    // The controller counts from 0 again: it was restarted, and has forgotten any path.
    last_goal_id_ = report.goal_id;
    unacknowledged_ = 0;
    return active() ? abort("the base controller restarted: the goal's path was lost") : verdict_;
  }
  if (!last_goal_id_) {
    // The first report is the baseline. Paths sent before it (none for an action goal, which
    // needs a report first) cannot be told apart: taken as counted.
    unacknowledged_ = 0;
  } else {
    unacknowledged_ -= std::min(unacknowledged_, report.goal_id - *last_goal_id_);
  }
  last_goal_id_ = report.goal_id;
  reported_stamp_ns_ = report.path_stamp_ns;
  if (!controllerOnGoal()) return verdict_;

  if (report.phase == "done") {
    if (!chair) return abort("the controller reports the goal reached, but there is no pose of the chair to check it");
    const double distance = (*chair - goal_).norm();
    if (distance > config_.goal_tolerance)
      return abort(format("the controller stopped %.3f m from the goal (goal_tolerance %.3f m)", distance,
                          config_.goal_tolerance));
    return succeed(format("reached: %.3f m from the goal", distance));
  }
  if (report.phase == "stopped") {
    if (!stopped_since_) stopped_since_ = now;
    stopped_reason_ = report.reason.empty() ? "no reason given" : report.reason;
    return update(now, chair);
  }
  if (report.phase == "idle")
    return abort("the controller dropped the path: " + (report.reason.empty() ? std::string("idle") : report.reason));
  stopped_since_.reset();  // rotating, translating, final_rotation: driving (again)
  return verdict_;
}

GoalVerdict NavigationGoalTracker::planFailed(const std::string& why) {
  if (!active()) return verdict_;
  return abort(why.empty() ? "not plannable" : why);
}

GoalVerdict NavigationGoalTracker::update(double now, const std::optional<Eigen::Vector2d>& chair) {
  if (!active()) return verdict_;
  if (chair) pose_seen_at_ = now;
  else if (now - pose_seen_at_ > config_.pose_timeout)
    return abort(format("no pose of the chair for %.1f s", now - pose_seen_at_));
  if (path_sent_ && unacknowledged_ > 0 && now - path_sent_at_ > config_.controller_timeout)
    return abort(format("the base controller did not take the path within %.1f s", config_.controller_timeout));
  if (stopped_since_ && now - *stopped_since_ > config_.stopped_timeout)
    return abort("the controller stopped (" + stopped_reason_ + ") for " +
                 format("%.1f s", now - *stopped_since_));
  return verdict_;
}

void NavigationGoalTracker::clear() { end(GoalVerdict::kNone, ""); }

GoalVerdict NavigationGoalTracker::abort(const std::string& why) { return end(GoalVerdict::kAborted, why); }

GoalVerdict NavigationGoalTracker::succeed(const std::string& how) { return end(GoalVerdict::kSucceeded, how); }

GoalVerdict NavigationGoalTracker::end(GoalVerdict verdict, const std::string& text) {
  verdict_ = verdict;
  text_ = text;
  path_sent_ = false;
  stopped_since_.reset();
  return verdict_;
}

}  // namespace wheelchair_nav
