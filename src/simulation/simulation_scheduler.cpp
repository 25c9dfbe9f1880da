#include "wheelchair_nav/simulation/simulation_scheduler.hpp"

#include <algorithm>
#include <cmath>

namespace wheelchair_nav {

SimulationScheduler::SimulationScheduler(const SimulationRates& rates)
    : physics_rate_(rates.physics), dt_(1.0 / rates.physics) {
  clock_every_ = stepsPer(rates.clock);
  encoder_every_ = stepsPer(rates.encoder);
  truth_every_ = stepsPer(rates.ground_truth);
  camera_every_ = stepsPer(rates.camera);
}

int64_t SimulationScheduler::stepsPer(double rate) const {
  return static_cast<int64_t>(std::llround(physics_rate_ / rate));
}

SimulationScheduler::Due SimulationScheduler::due(int64_t step, bool camera_burst) const {
  const int64_t frame_every = camera_burst ? std::max<int64_t>(1, camera_every_ / 3) : camera_every_;
  Due d;
  d.clock = step % clock_every_ == 0;
  d.encoders = step % encoder_every_ == 0;
  d.ground_truth = step % truth_every_ == 0;
  d.camera = step % frame_every == 0;
  return d;
}

}  // namespace wheelchair_nav
