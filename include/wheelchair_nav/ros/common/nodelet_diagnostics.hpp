#pragma once
// /diagnostics for one nodelet: a diagnostic_updater::Updater (hardware id "wheelchair")
// driven by a timer, plus input-rate checks (FrequencyStatus) that the callbacks tick.
#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <ros/ros.h>

#include <deque>
#include <memory>
#include <string>

namespace wheelchair_nav {

class NodeletDiagnostics {
 public:
  /// `node_name`: the nodelet's name (getName()); statuses are "<node_name>: <task>".
  NodeletDiagnostics(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh, const std::string& node_name)
      : updater_(nh, private_nh, node_name) {
    updater_.setHardwareID("wheelchair");
    // The updater publishes at its own ~diagnostic_period (1 s); it is polled faster. A task that
    // throws must not end the manager (every nodelet in it): logged, the next poll tries again.
    timer_ = ros::NodeHandle(nh).createTimer(ros::Duration(0.25), [this, node_name](const ros::TimerEvent&) {
      try {
        updater_.update();
      } catch (const std::exception& e) {
        ROS_ERROR_THROTTLE(5.0, "%s: a diagnostics task failed: %s", node_name.c_str(), e.what());
      } catch (...) {
        ROS_ERROR_THROTTLE(5.0, "%s: a diagnostics task failed (not a std::exception)", node_name.c_str());
      }
    });
  }

  diagnostic_updater::Updater& updater() { return updater_; }

  /// A rate check on an input, named `name`: WARN outside [min_hz, max_hz] over the last 5 s
  /// (ERROR when nothing arrived). Call tick() on the returned status for each message.
  diagnostic_updater::FrequencyStatus& addRate(const std::string& name, double min_hz, double max_hz) {
    bounds_.push_back({min_hz, max_hz});
    Bounds& b = bounds_.back();  // a deque: the addresses the status keeps stay valid
    rates_.push_back(std::make_unique<diagnostic_updater::FrequencyStatus>(
        diagnostic_updater::FrequencyStatusParam(&b.min_hz, &b.max_hz, 0.1, 5), name));
    updater_.add(*rates_.back());
    return *rates_.back();
  }

  template <typename Callback>
  void add(const std::string& name, Callback callback) {
    updater_.add(name, callback);
  }

 private:
  struct Bounds {
    double min_hz, max_hz;
  };
  diagnostic_updater::Updater updater_;
  std::deque<Bounds> bounds_;
  std::deque<std::unique_ptr<diagnostic_updater::FrequencyStatus>> rates_;
  ros::Timer timer_;
};

}  // namespace wheelchair_nav
