#include "wheelchair_nav/localization/encoder/time_jump_gate.hpp"

#include <utility>

namespace wheelchair_nav {

std::vector<GatedEncoderReading> TimeJumpGate::admit(const GatedEncoderReading& r, double last_t) {
  const bool jump_back = passed_any_ && r.t < last_t - max_reorder_s_;
  if (!jump_back) {
    dropped_ += held_.size();  // a lone late reading (or a few): not a new timeline
    held_.clear();
    passed_any_ = true;
    return {r};
  }
  if (!held_.empty() && !(r.t > held_.back().t)) {  // not going on from the held ones
    dropped_ += held_.size();
    held_.clear();
  }
  held_.push_back(r);
  if (held_.size() < kConfirmations) return {};
  return std::exchange(held_, {});
}

}  // namespace wheelchair_nav
