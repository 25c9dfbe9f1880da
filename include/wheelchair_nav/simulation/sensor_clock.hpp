#pragma once
// A simulated sensor's driver clock (issue 23, 1): a real driver stamps a sample when it
// arrives, not when it was taken. The Kinect's frame reaches the driver tens of milliseconds
// after its exposure, the stamp jitters with the USB and the scheduler, a frame is now and
// then late or lost, and a sensor on another computer stamps with that computer's clock.
// The simulator renders at the exposure instant; this class says what the driver would stamp
// and when the frame goes out. The simulated truth (ground_truth) keeps exact stamps.
#include <cstdint>
#include <random>
#include <string>

namespace wheelchair_nav {

/// One stream's timing (all s); the defaults are exact stamps.
struct SensorClockParams {
  double latency = 0.0;           ///< from the sample's instant to its arrival, in [0, 1]
  double jitter = 0.0;            ///< the stamp's jitter: std of a Gaussian cut at 3 sigma, in [0, 0.1]
  double drop_probability = 0.0;  ///< per sample: never delivered, in [0, 1)
  double late_probability = 0.0;  ///< per sample: arrives late_delay later than the others, in [0, 1)
  double late_delay = 0.1;        ///< in [0, 1]
  double offset = 0.0;            ///< this sensor's clock minus the simulation's, in [-0.5, 0.5]
                                  ///< (stamps stay > 0: the simulation starts at 1 s)

  /// Whether every stamp is exactly the sample's instant (nothing drawn).
  bool exact() const {
    return latency == 0.0 && jitter == 0.0 && drop_probability == 0.0 && late_probability == 0.0 && offset == 0.0;
  }
  /// Empty when valid, else "field: why" for the first bad value.
  std::string validate() const;
};

class SensorClock {
 public:
  struct Sample {
    bool delivered = true;  ///< false: dropped on the way
    bool late = false;
    double stamp = 0.0;     ///< what the driver stamps (the sensor's clock)
    double arrival = 0.0;   ///< when it arrives and goes out (the simulation's clock)
  };

  /// `seed`: the stream's own (a seed reproduces its stamps, whatever the other streams draw;
  /// mixed, so that an engine elsewhere seeded with the same number draws other numbers).
  SensorClock(const SensorClockParams& params, uint64_t seed);

  /// The sample taken at `t` (increasing from call to call). Samples arrive in order (a frame
  /// after a late one waits for it) and their stamps increase, as one driver's do.
  Sample sample(double t);

  const SensorClockParams& params() const { return params_; }

 private:
  double uniform();
  double cutGaussian();  // standard normal, |z| <= 3

  SensorClockParams params_;
  std::mt19937_64 rng_;  // the engine's sequence is fixed by the standard; the draws are ours
  double last_arrival_, last_stamp_;
};

}  // namespace wheelchair_nav
