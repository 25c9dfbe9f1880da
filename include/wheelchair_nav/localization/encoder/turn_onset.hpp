#pragma once
// Casters swivel when a chair starts to turn on the spot, and twist it a little more or less
// than its wheels say, once per turn and over the turn's first moments (the paper's chair lost
// its heading mostly at the turns). TurnOnsetTracker finds those moments in the encoder motion,
// so that the twist can be learned (EncoderSelfCalibration) and predicted (EncoderCalibration).
#include <limits>

namespace wheelchair_nav {

struct TurnOnsetConfig {
  double pivot_rate_rad_s = 0.1;  ///< turning faster than this ...
  double pivot_max_speed = 0.05;  ///< ... while moving slower than this [m/s] is a turn on the spot
  double duration_s = 0.5;        ///< the casters settle within this after the turn starts
};

class TurnOnsetTracker {
 public:
  explicit TurnOnsetTracker(const TurnOnsetConfig& config = TurnOnsetConfig()) : config_(config) {}

  /// Feeds the encoder motion over [t0, t1] (distance [m] and turn [rad], in time order, each
  /// interval once) and returns its share of a turn onset: +-(the part of the first duration_s
  /// of a turn on the spot that [t0, t1] covers) / duration_s, signed as the turn; 0 elsewhere.
  /// Over one whole onset the shares add up to +-1.
  double share(double distance_m, double turn_rad, double t0, double t1);
  void reset();

 private:
  TurnOnsetConfig config_;
  bool pivoting_ = false;
  double onset_t_ = -std::numeric_limits<double>::infinity();
  double sign_ = 0.0;
};

}  // namespace wheelchair_nav
