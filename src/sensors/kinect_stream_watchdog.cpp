#include "wheelchair_nav/sensors/kinect_stream_watchdog.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
constexpr double kRateWindow = 1.0;  // s
bool positiveFinite(double v) { return v > 0.0 && std::isfinite(v); }
}  // namespace

std::string KinectWatchdogConfig::validate() const {
  if (!positiveFinite(frame_timeout)) return "frame_timeout: must be finite and > 0";
  if (!positiveFinite(reconnect_interval)) return "reconnect_interval: must be finite and > 0";
  if (!positiveFinite(expected_rate)) return "expected_rate: must be finite and > 0";
  if (!(rate_tolerance > 0.0 && rate_tolerance < 1.0)) return "rate_tolerance: must be in (0, 1)";
  // A timeout shorter than two frame periods would call every late frame a lost device.
  if (frame_timeout < 2.0 / expected_rate) return "frame_timeout: must be at least two frame periods (2 / expected_rate)";
  return "";
}

KinectStreamWatchdog::KinectStreamWatchdog(const KinectWatchdogConfig& config) : config_(config) {
  const std::string why = config.validate();
  if (!why.empty()) throw std::invalid_argument(why);
}

void KinectStreamWatchdog::opened(double t) {
  state_ = State::kWaiting;
  opened_at_ = t;
  ++attempts_;
  recent_.clear();
}

void KinectStreamWatchdog::frame(double t) {
  if (state_ == State::kClosed) return;  // a late callback after closing
  state_ = State::kStreaming;
  last_frame_ = t;
  have_frame_ = true;
  ++frames_;
  last_problem_.clear();
  recent_.push_back(t);
  while (!recent_.empty() && recent_.front() < t - kRateWindow) recent_.pop_front();
}

void KinectStreamWatchdog::closed(double t, const std::string& why) {
  if (state_ == State::kStreaming) ++losses_;
  if (state_ == State::kClosed) ++attempts_;  // an attempt that failed before opening
  state_ = State::kClosed;
  ever_closed_ = true;
  last_close_ = t;
  last_problem_ = why;
  recent_.clear();
}

bool KinectStreamWatchdog::stalled(double t) const {
  if (state_ == State::kClosed) return false;
  const double since = state_ == State::kStreaming ? last_frame_ : opened_at_;
  return t - since > config_.frame_timeout;
}

bool KinectStreamWatchdog::reconnectDue(double t) const {
  return state_ == State::kClosed && (!ever_closed_ || t - last_close_ >= config_.reconnect_interval);
}

double KinectStreamWatchdog::frameRate(double t) const {
  size_t n = 0;
  double first = 0.0, last = 0.0;
  for (double f : recent_) {
    if (f < t - kRateWindow) continue;
    if (n == 0) first = f;
    last = f;
    ++n;
  }
  if (n < 2 || !(last > first)) return 0.0;
  return static_cast<double>(n - 1) / (last - first);
}

bool KinectStreamWatchdog::rateOff(double t) const {
  if (state_ != State::kStreaming) return false;
  const double rate = frameRate(t);
  return rate < config_.expected_rate * (1.0 - config_.rate_tolerance) ||
         rate > config_.expected_rate * (1.0 + config_.rate_tolerance);
}

double KinectStreamWatchdog::silence(double t) const {
  if (state_ == State::kWaiting) return t - opened_at_;
  return have_frame_ ? t - last_frame_ : -1.0;
}

}  // namespace wheelchair_nav
