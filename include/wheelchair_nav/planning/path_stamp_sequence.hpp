#pragma once
// The stamps of the planner's paths to the controller, in exact ns. A path's stamp is its id
// (echoed in controller_state): no two paths may share one, so each is later than the last
// (1 ns after it if not). A plan is stamped with its start pose's stamp, a stop with now.
// When the clock went back (a bag loop, a restarted simulator), 1 ns after the last path
// would be a stamp in the future, which the controller refuses: the sequence starts again.
#include <cmath>
#include <cstdint>

#include "wheelchair_nav/common/stamp_freshness.hpp"

namespace wheelchair_nav {

class PathStampSequence {
 public:
  /// `clock_back_tolerance_ns`: the last path's stamp may be this far ahead of now without the
  /// clock having gone back (a pose stamped a little ahead). The controller's future tolerance
  /// (StampFreshness's, 0.2 s): a path further ahead it would refuse.
  explicit PathStampSequence(int64_t clock_back_tolerance_ns = std::llround(StampFreshness().future_tolerance * 1e9))
      : tolerance_ns_(clock_back_tolerance_ns) {}

  /// A plan's stamp: `pose_ns`, its start pose's (now for 0, a static chain's), or 1 ns after
  /// the last path's if not later.
  int64_t plan(int64_t pose_ns, int64_t now_ns);
  /// A stop's stamp: now when no path was sent yet, else 1 ns after the last path's.
  int64_t stop(int64_t now_ns);
  int64_t last() const { return last_ns_; }
  /// The clock went back at the latest plan() or stop(): the sequence started again from it
  /// (once per jump: the caller's WARN).
  bool restarted() const { return restarted_; }

 private:
  /// Forgets the last stamp when `now_ns` is more than the tolerance before it.
  void restartIfClockWentBack(int64_t now_ns);

  int64_t tolerance_ns_;
  int64_t last_ns_ = 0;  ///< the last path's stamp; 0: none yet
  bool restarted_ = false;
};

}  // namespace wheelchair_nav
