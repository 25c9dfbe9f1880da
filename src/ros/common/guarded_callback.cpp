#include "wheelchair_nav/ros/common/guarded_callback.hpp"

namespace wheelchair_nav {

namespace {
constexpr std::chrono::seconds kLogPeriod{2};    // the throttle, per callback
constexpr std::chrono::seconds kRecentError{10}; // ERROR this long after a failure, then WARN
}  // namespace

void CallbackFailures::record(const std::string& callback, const std::string& what) {
  const Clock::time_point now = Clock::now();
  bool log = false;
  size_t count = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
    count = count_;
    last_ = callback + " failed: " + what;
    last_time_ = now;
    auto logged = last_logged_.find(callback);
    if (logged == last_logged_.end() || now - logged->second >= kLogPeriod) {
      last_logged_[callback] = now;
      log = true;
    }
  }
  // Our own throttle: ROS_*_THROTTLE keeps one clock per call site, shared by every nodelet.
  if (log)
    ROS_ERROR("%s: %s failed: %s (%zu callback failures so far; the nodelet carries on)", node_.c_str(), callback.c_str(),
              what.c_str(), count);
}

void CallbackFailures::report(diagnostic_updater::DiagnosticStatusWrapper& s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  using diagnostic_msgs::DiagnosticStatus;
  if (count_ == 0) s.summary(DiagnosticStatus::OK, "no callback failed");
  else if (Clock::now() - last_time_ < kRecentError) s.summary(DiagnosticStatus::ERROR, last_);
  else s.summary(DiagnosticStatus::WARN, "earlier: " + last_);
  s.add("callback failures", count_);
  s.add("last failure", last_);
}

size_t CallbackFailures::count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return count_;
}

std::string CallbackFailures::last() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_;
}

}  // namespace wheelchair_nav
