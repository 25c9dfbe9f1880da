#pragma once
// The simulator's faults applied (issue 6): the schedule (FaultSchedule) says which fault is
// active when; this says what it does to the clock, the encoder readings and each depth frame.
// ROS-free, times in seconds: `since_start` is sim time since the start, `t_physics` sim time.
#include <cstdint>
#include <string>
#include <vector>

#include "wheelchair_nav/simulation/fault_schedule.hpp"

namespace wheelchair_nav {

/// One wheel-encoder reading as the hardware would send it (before the counters' wrap).
struct SimulatedEncoderReading {
  double stamp = 0.0;  ///< s, as published
  int64_t left_ticks = 0, right_ticks = 0;
};

/// What the faults make of one depth frame.
struct DepthFrameFaults {
  enum class Content {
    kRendered,  ///< the rendered image (all zeros when `zeroed`)
    kFrozen,    ///< the camera's previous image again
    kNan,       ///< a 32FC1 image of NaN
    kEmpty,     ///< 0 x 0
  };
  Content content = Content::kRendered;
  bool zeroed = false;       ///< no return anywhere (depth dropout)
  bool wrong_frame = false;  ///< in a frame nobody publishes
  bool restamped = false;    ///< stamped `stamp`, not the frame's time
  double stamp = 0.0;
};

class FaultInjector {
 public:
  /// `start_time`: sim time of the start; `glitch_time` (s after it, < 0: none) and
  /// `glitch_ticks`: the one absurd left-encoder jump of the glitch_time parameter.
  FaultInjector(FaultSchedule schedule, double start_time, double glitch_time, int64_t glitch_ticks);

  const FaultSchedule& schedule() const { return schedule_; }

  /// What happens at the start of a physics step, before the physics.
  struct StepEvents {
    bool clock_jumped_back = false;  ///< clockOffset() has just changed
    double pause_wall_s = 0.0;       ///< > 0: the simulation stands still this long (wall) now
    bool release_extrinsics = false; ///< the withheld camera extrinsics go out now
  };
  StepEvents beginStep(double t_physics, double since_start);
  /// s added to every stamp (clock_back: 10 s earlier each time, never before the start).
  double clockOffset() const { return clock_offset_; }
  /// The camera extrinsics are held back (an extrinsic_late fault is scheduled and not over).
  bool extrinsicsWithheld() const { return extrinsics_withheld_; }

  /// After each physics step, with the true left counter: a stuck wheel does not count.
  void trackLeftWheel(int64_t left_ticks, double since_start);
  /// Whether the encoders are silent now (encoder_dropout).
  bool encodersDropped(double since_start) const;
  /// The reading at an encoder step from the true counters: the stuck wheel's lost ticks and
  /// the glitch or encoder_jump taken into account; stamped 5 s ahead during encoder_future_stamp
  /// or with `stamped_ahead` (the simulator's set_encoder_future_stamp switch).
  SimulatedEncoderReading encoderReading(double stamp, int64_t left_ticks, int64_t right_ticks, double t_physics,
                                double since_start, bool stamped_ahead = false);
  /// The readings to send now, in order: with encoder_out_of_order each one is held until the
  /// next has gone out first.
  std::vector<SimulatedEncoderReading> encoderSendOrder(const SimulatedEncoderReading& reading, double since_start);

  /// The faults of a depth frame stamped `stamp`; `has_previous`: the camera sent an image
  /// before (a frozen camera repeats it); `depth_lost`: the set_depth_dropout service's state.
  DepthFrameFaults depthFrame(double stamp, double since_start, bool has_previous, bool depth_lost) const;
  /// Whether the camera named `camera` sees no return at all now (obstacle_camera_blind hits
  /// the camera named "obstacle_camera", as the platform files name the obstacle Kinect).
  bool cameraBlind(const std::string& camera, double since_start) const;

 private:
  double pauseLength(double since_start) const;

  FaultSchedule schedule_;
  double start_time_, glitch_at_;
  int64_t glitch_ticks_;
  bool glitch_sent_ = false;
  bool extrinsics_withheld_ = false;
  double clock_offset_ = 0.0;
  int64_t left_ticks_lost_ = 0, last_left_ticks_ = 0;
  bool holding_ = false;
  SimulatedEncoderReading held_;
};

}  // namespace wheelchair_nav
