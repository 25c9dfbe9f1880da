#pragma once
// Every nodelet callback behind a guard: an exception that escapes a roscpp callback
// terminates the nodelet manager, and with it every nodelet of the stack in that process (issue
// 22: one NaN camera_info did). The guard catches it, logs "<nodelet>: <callback> failed: what"
// (throttled per callback), counts it and names the last failure in the nodelet's /diagnostics;
// the nodelet keeps running. Usage, in place of nh.subscribe / createTimer / advertiseService:
//   sub_ = callbacks_.subscribe(nh, "waypoints", 2, &C::onWaypoints, this);
//   timer_ = callbacks_.timer(nh, "control", ros::Duration(0.05), &C::onTimer, this, [this] { stop(); });
//   srv_ = callbacks_.service(private_nh, "save_map", &C::onSave, this);
//   x.registerCallback(callbacks_.wrap("name", [this](...) { ... }));  // any other callback
//   callbacks_.addTo(*diagnostics_);  // the "<node>: callbacks" status
#include <boost/function.hpp>
#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <ros/ros.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

#include "wheelchair_nav/ros/common/nodelet_diagnostics.hpp"

namespace wheelchair_nav {

/// What the guarded callbacks of one nodelet failed with (shared by the wrappers, thread-safe).
class CallbackFailures {
 public:
  explicit CallbackFailures(std::string node) : node_(std::move(node)) {}
  /// Logs (at most every 2 s per callback) and counts one failure of `callback`.
  void record(const std::string& callback, const std::string& what);
  /// The "callbacks" status: OK, ERROR for 10 s after a failure (naming it), then WARN.
  void report(diagnostic_updater::DiagnosticStatusWrapper& s) const;
  size_t count() const;
  /// "<callback> failed: what", or "" if none failed.
  std::string last() const;

 private:
  using Clock = std::chrono::steady_clock;
  const std::string node_;
  mutable std::mutex mutex_;
  size_t count_ = 0;
  std::string last_;
  Clock::time_point last_time_;
  std::map<std::string, Clock::time_point> last_logged_;  // per callback, for the throttle
};

class CallbackGuard {
 public:
  /// `node`: the nodelet's name as its log lines spell it ("base_controller").
  explicit CallbackGuard(std::string node) : failures_(std::make_shared<CallbackFailures>(std::move(node))) {}

  /// `f` behind the guard, called with the wrapper's arguments; a callback that returns a value
  /// (a service's bool) returns a value-initialised one (false) when it threw. `on_failure`,
  /// if given, runs after a failure (guarded too): e.g. a controller's stop command.
  template <typename F>
  auto wrap(std::string callback, F f, std::function<void()> on_failure = {}) const {
    return [failures = failures_, callback = std::move(callback), f = std::move(f),
            on_failure = std::move(on_failure)](auto&&... args) {
      using Result = decltype(f(std::forward<decltype(args)>(args)...));
      try {
        return f(std::forward<decltype(args)>(args)...);
      } catch (const std::exception& e) {
        failures->record(callback, e.what());
      } catch (...) {
        failures->record(callback, "an exception that is not a std::exception");
      }
      if (on_failure) {
        try {
          on_failure();
        } catch (const std::exception& e) {
          failures->record(callback + " (after a failure)", e.what());
        } catch (...) {
          failures->record(callback + " (after a failure)", "an exception that is not a std::exception");
        }
      }
      if constexpr (!std::is_void_v<Result>) return Result{};
    };
  }

  /// nh.subscribe(topic, queue, fp, obj), the callback named after the topic.
  template <typename M, typename T>
  ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic, uint32_t queue_size, void (T::*fp)(M), T* obj,
                            const ros::TransportHints& hints = ros::TransportHints()) const {
    using Message = typename ros::ParameterAdapter<M>::Message;
    return nh.subscribe<Message, M>(topic, queue_size,
                                    boost::function<void(M)>(wrap(topic, [fp, obj](M m) { (obj->*fp)(m); })),
                                    ros::VoidConstPtr(), hints);
  }

  template <typename T>
  ros::Timer timer(ros::NodeHandle& nh, const std::string& name, ros::Duration period,
                   void (T::*fp)(const ros::TimerEvent&), T* obj, std::function<void()> on_failure = {}) const {
    return nh.createTimer(period, ros::TimerCallback(wrap(
                                      name + " timer", [fp, obj](const ros::TimerEvent& e) { (obj->*fp)(e); },
                                      std::move(on_failure))));
  }

  template <typename T>
  ros::WallTimer wallTimer(ros::NodeHandle& nh, const std::string& name, ros::WallDuration period,
                           void (T::*fp)(const ros::WallTimerEvent&), T* obj) const {
    return nh.createWallTimer(
        period, ros::WallTimerCallback(wrap(name + " timer", [fp, obj](const ros::WallTimerEvent& e) { (obj->*fp)(e); })));
  }

  /// A service whose callback threw answers false (the caller sees the call fail).
  template <typename T, typename MReq, typename MRes>
  ros::ServiceServer service(ros::NodeHandle& nh, const std::string& name, bool (T::*fp)(MReq&, MRes&), T* obj) const {
    return nh.advertiseService<MReq, MRes>(
        name, boost::function<bool(MReq&, MRes&)>(wrap(name + " service", [fp, obj](MReq& req, MRes& res) {
          return (obj->*fp)(req, res);
        })));
  }

  /// Adds the "callbacks" status to the nodelet's /diagnostics.
  void addTo(NodeletDiagnostics& diagnostics) const {
    diagnostics.add("callbacks", [failures = failures_](diagnostic_updater::DiagnosticStatusWrapper& s) { failures->report(s); });
  }

  const CallbackFailures& failures() const { return *failures_; }

 private:
  std::shared_ptr<CallbackFailures> failures_;  // shared with the wrappers, which may outlive this
};

}  // namespace wheelchair_nav
