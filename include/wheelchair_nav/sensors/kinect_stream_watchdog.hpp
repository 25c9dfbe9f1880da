#pragma once
// The Kinect driver's view of its device, ROS-free (times in seconds of any steady clock):
// whether frames still arrive (an unplugged Kinect often just goes silent), the frame rate
// over the last second, and when to try opening the device again after it was lost.
#include <cstddef>
#include <deque>
#include <string>

namespace wheelchair_nav {

struct KinectWatchdogConfig {
  double frame_timeout = 1.0;       ///< s without a frame on an open device: lost
  double reconnect_interval = 2.0;  ///< s between attempts to open the device
  double expected_rate = 30.0;      ///< Hz the device streams at
  double rate_tolerance = 0.2;      ///< relative: a rate outside expected_rate * (1 -/+ this) is off

  /// Empty when valid, else "key: why".
  std::string validate() const;
};

class KinectStreamWatchdog {
 public:
  enum class State {
    kClosed,     ///< not open (never opened, or lost): reconnectDue() says when to try
    kWaiting,    ///< opened, no frame yet
    kStreaming,  ///< frames arrive
  };

  /// Throws std::invalid_argument when the config does not validate.
  explicit KinectStreamWatchdog(const KinectWatchdogConfig& config);

  /// The device was opened and started at t.
  void opened(double t);
  /// A frame arrived at t.
  void frame(double t);
  /// The device was closed at t (lost, or failed to open) because of `why`; the next attempt
  /// is due reconnect_interval later.
  void closed(double t, const std::string& why);

  /// Open, but no frame for frame_timeout (since the last frame, or since opening).
  bool stalled(double t) const;
  /// Closed and the reconnect interval since the last close has passed (at once before the
  /// first attempt).
  bool reconnectDue(double t) const;
  /// Frames per second over the last second (0 with fewer than two frames in it).
  double frameRate(double t) const;
  /// Streaming and frameRate(t) outside the expected rate's tolerance.
  bool rateOff(double t) const;

  State state() const { return state_; }
  size_t frames() const { return frames_; }
  /// Times the device was lost after it had streamed (not failed opening attempts).
  size_t losses() const { return losses_; }
  /// Attempts to open the device, successful or not.
  size_t openAttempts() const { return attempts_; }
  const std::string& lastProblem() const { return last_problem_; }
  /// Seconds since the last frame (since opening without one); negative when never streamed.
  double silence(double t) const;
  const KinectWatchdogConfig& config() const { return config_; }

 private:
  KinectWatchdogConfig config_;
  State state_ = State::kClosed;
  bool ever_closed_ = false;
  double last_close_ = 0.0;
  double opened_at_ = 0.0;
  double last_frame_ = 0.0;
  bool have_frame_ = false;
  size_t frames_ = 0, losses_ = 0, attempts_ = 0;
  std::string last_problem_;
  std::deque<double> recent_;  ///< frame times within the last second
};

}  // namespace wheelchair_nav
