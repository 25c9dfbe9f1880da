#pragma once
// Fault injection for the simulator (issue 6): which sensor or clock fault is active when, from
// specs "type:start:duration" (sim seconds from the start; duration 0 = a single event at
// start). Parsing refuses unknown types and bad numbers, naming the spec.
#include <string>
#include <vector>

namespace wheelchair_nav {

enum class FaultType {
  kDepthDropout,      // depth images with no return anywhere (zeros)
  kDepthFrozen,       // the same depth image again and again
  kDepthNan,          // 32FC1 images of NaN
  kDepthEmpty,        // 0 x 0 images (empty clouds)
  kDepthWrongFrame,   // images in a frame nobody publishes
  kDepthFutureStamp,  // stamped 5 s ahead
  kDepthPastStamp,    // stamped 30 s behind
  kDepthBurst,        // three frames per camera period
  kEncoderDropout,    // no readings
  kEncoderStuckWheel, // the left counter stops counting
  kEncoderJump,       // one absurd jump on the left counter
  kEncoderOutOfOrder, // consecutive readings published swapped
  kEncoderFutureStamp,// readings stamped 5 s ahead (a driver's clock off)
  kObstacleCameraBlind, // the obstacle Kinect alone sees no return anywhere (a covered lens)
  kExtrinsicLate,     // the camera extrinsics appear only after the fault ends
  kClockBack,         // sim time jumps back by 10 s (every stamp after it too)
  kClockPause,        // the simulation stops for `duration` wall seconds
};

struct Fault {
  FaultType type;
  double start = 0.0;     // s of sim time after the start
  double duration = 0.0;  // s (sim, or wall for kClockPause)
};

const char* toString(FaultType type);
/// All fault names, in the enum's order (the bench's rows).
std::vector<std::string> faultTypeNames();

/// Parses "type:start:duration"; throws std::invalid_argument naming the spec.
Fault parseFault(const std::string& spec);

class FaultSchedule {
 public:
  FaultSchedule() = default;
  explicit FaultSchedule(std::vector<Fault> faults) : faults_(std::move(faults)) {}
  /// Whether a fault of `type` covers `t` (s since the start): start <= t < start + duration.
  bool active(FaultType type, double t) const;
  /// For single events (duration 0): true once, at the first t >= start.
  bool fire(FaultType type, double t);
  bool empty() const { return faults_.empty(); }
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
  std::vector<bool> fired_;
};

}  // namespace wheelchair_nav
