#include "wheelchair_nav/simulation/sensor_clock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheelchair_nav {
namespace {

constexpr double kMinSpacing = 1e-6;  // s between two arrivals or two stamps of one stream
constexpr double kJitterCut = 3.0;    // sigmas

// The engine's seed: `seed` mixed (splitmix64), so that the clock's draws never repeat those of
// another engine seeded with the same number (the simulated Kinects' noise).
uint64_t clockSeed(uint64_t seed) {
  uint64_t z = seed ^ 0x636c6f636b000000ull;  // "clock"
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::string outside(const char* field, double value, double lo, double hi, bool hi_open = false) {
  if (std::isfinite(value) && value >= lo && (hi_open ? value < hi : value <= hi)) return "";
  return std::string(field) + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + (hi_open ? ")" : "]") +
         ", got " + std::to_string(value);
}

}  // namespace

std::string SensorClockParams::validate() const {
  for (const std::string& problem :
       {outside("latency", latency, 0.0, 1.0), outside("jitter", jitter, 0.0, 0.1),
        outside("drop_probability", drop_probability, 0.0, 1.0, true),
        outside("late_probability", late_probability, 0.0, 1.0, true), outside("late_delay", late_delay, 0.0, 1.0),
        outside("offset", offset, -0.5, 0.5)})
    if (!problem.empty()) return problem;
  return "";
}

SensorClock::SensorClock(const SensorClockParams& params, uint64_t seed)
    : params_(params),
      rng_(clockSeed(seed)),
      last_arrival_(-std::numeric_limits<double>::infinity()),
      last_stamp_(-std::numeric_limits<double>::infinity()) {}

double SensorClock::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)

double SensorClock::cutGaussian() {
  for (;;) {  // Box-Muller, redrawn beyond the cut (0.27 % of draws)
    const double u1 = 1.0 - uniform(), u2 = uniform();
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    if (std::abs(z) <= kJitterCut) return z;
  }
}

SensorClock::Sample SensorClock::sample(double t) {
  Sample s;
  if (params_.exact()) {
    s.stamp = s.arrival = t;
    return s;
  }
  // The same draws for every sample, whatever happens to it: a seed gives one sequence.
  const double drop = uniform(), late = uniform(), z = cutGaussian();
  s.delivered = drop >= params_.drop_probability;
  s.late = late < params_.late_probability;
  if (!s.delivered) return s;
  s.arrival = std::max(t + params_.latency + (s.late ? params_.late_delay : 0.0), last_arrival_ + kMinSpacing);
  s.stamp = std::max(s.arrival + params_.jitter * z + params_.offset, last_stamp_ + kMinSpacing);
  last_arrival_ = s.arrival;
  last_stamp_ = s.stamp;
  return s;
}

}  // namespace wheelchair_nav
