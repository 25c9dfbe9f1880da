#include "wheelchair_nav/simulation/fault_injector.hpp"

#include <algorithm>

namespace wheelchair_nav {

FaultInjector::FaultInjector(FaultSchedule schedule, double start_time, double glitch_time, int64_t glitch_ticks)
    : schedule_(std::move(schedule)),
      start_time_(start_time),
      glitch_at_(glitch_time >= 0.0 ? start_time + glitch_time : -1.0),
      glitch_ticks_(glitch_ticks) {
  for (const Fault& f : schedule_.faults())
    if (f.type == FaultType::kExtrinsicLate) extrinsics_withheld_ = true;
}

FaultInjector::StepEvents FaultInjector::beginStep(double t_physics, double since_start) {
  StepEvents e;
  if (schedule_.fire(FaultType::kClockBack, since_start)) {
    // Every stamp from here on is 10 s earlier (never before the start: time stays > 0).
    clock_offset_ -= std::min(10.0, t_physics + clock_offset_ - start_time_);
    e.clock_jumped_back = true;
  }
  if (schedule_.fire(FaultType::kClockPause, since_start)) e.pause_wall_s = pauseLength(since_start);
  if (extrinsics_withheld_ && !schedule_.active(FaultType::kExtrinsicLate, since_start)) {
    extrinsics_withheld_ = false;
    e.release_extrinsics = true;
  }
  return e;
}

double FaultInjector::pauseLength(double since_start) const {
  for (const Fault& f : schedule_.faults())
    if (f.type == FaultType::kClockPause && since_start >= f.start) return f.duration;
  return 0.0;
}

void FaultInjector::trackLeftWheel(int64_t left_ticks, double since_start) {
  if (schedule_.active(FaultType::kEncoderStuckWheel, since_start)) left_ticks_lost_ += left_ticks - last_left_ticks_;
  last_left_ticks_ = left_ticks;
}

bool FaultInjector::encodersDropped(double since_start) const {
  return schedule_.active(FaultType::kEncoderDropout, since_start);
}

SimulatedEncoderReading FaultInjector::encoderReading(double stamp, int64_t left_ticks, int64_t right_ticks, double t_physics,
                                             double since_start, bool stamped_ahead) {
  if (stamped_ahead || schedule_.active(FaultType::kEncoderFutureStamp, since_start)) stamp += 5.0;
  bool glitch = !glitch_sent_ && glitch_at_ >= 0.0 && t_physics >= glitch_at_;
  glitch_sent_ = glitch_sent_ || glitch;
  glitch = schedule_.fire(FaultType::kEncoderJump, since_start) || glitch;
  return {stamp, left_ticks - left_ticks_lost_ + (glitch ? glitch_ticks_ : 0), right_ticks};
}

std::vector<SimulatedEncoderReading> FaultInjector::encoderSendOrder(const SimulatedEncoderReading& reading, double since_start) {
  if (schedule_.active(FaultType::kEncoderOutOfOrder, since_start) && !holding_) {
    held_ = reading;
    holding_ = true;
    return {};
  }
  std::vector<SimulatedEncoderReading> out{reading};
  if (holding_) out.push_back(held_);
  holding_ = false;
  return out;
}

bool FaultInjector::cameraBlind(const std::string& camera, double since_start) const {
  return camera == "obstacle_camera" && schedule_.active(FaultType::kObstacleCameraBlind, since_start);
}

DepthFrameFaults FaultInjector::depthFrame(double stamp, double since_start, bool has_previous, bool depth_lost) const {
  const auto active = [&](FaultType type) { return schedule_.active(type, since_start); };
  DepthFrameFaults f;
  f.wrong_frame = active(FaultType::kDepthWrongFrame);
  f.stamp = stamp;
  if (active(FaultType::kDepthFutureStamp)) f.restamped = true, f.stamp = stamp + 5.0;
  if (active(FaultType::kDepthPastStamp)) f.restamped = true, f.stamp = std::max(0.001, stamp - 30.0);
  using Content = DepthFrameFaults::Content;
  if (active(FaultType::kDepthFrozen) && has_previous) f.content = Content::kFrozen;
  else if (active(FaultType::kDepthNan)) f.content = Content::kNan;
  else if (active(FaultType::kDepthEmpty)) f.content = Content::kEmpty;
  else f.zeroed = depth_lost || active(FaultType::kDepthDropout);
  return f;
}

}  // namespace wheelchair_nav
