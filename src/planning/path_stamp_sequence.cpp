#include "wheelchair_nav/planning/path_stamp_sequence.hpp"

namespace wheelchair_nav {

int64_t PathStampSequence::plan(int64_t pose_ns, int64_t now_ns) {
  restartIfClockWentBack(now_ns);
  if (pose_ns == 0) pose_ns = now_ns;  // a static chain's pose holds at any time: now
  last_ns_ = pose_ns > last_ns_ ? pose_ns : last_ns_ + 1;
  return last_ns_;
}

int64_t PathStampSequence::stop(int64_t now_ns) {
  restartIfClockWentBack(now_ns);
  last_ns_ = last_ns_ == 0 ? now_ns : last_ns_ + 1;
  return last_ns_;
}

void PathStampSequence::restartIfClockWentBack(int64_t now_ns) {
  // A stamp before the jump may come again after it: the controller, restarted with the
  // clock or refusing what it holds as older, does not confuse the two.
  restarted_ = last_ns_ != 0 && now_ns < last_ns_ - tolerance_ns_;
  if (restarted_) last_ns_ = 0;
}

}  // namespace wheelchair_nav
