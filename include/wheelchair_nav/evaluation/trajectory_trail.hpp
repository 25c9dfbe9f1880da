#pragma once
// A trajectory for display (rviz's Path): poses kept when the pose has moved enough since the
// last kept one, the oldest dropped beyond a cap, and started over when time jumps back (a
// looping bag), so a long run stays cheap to draw and a replay does not join two passes.
#include <cstddef>
#include <deque>
#include <string>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

struct TrajectoryTrailConfig {
  // A display trail of the last ~50 m: a long session must not grow it (nor its Path
  // messages) without end.
  double min_distance = 0.05;  // m moved before another pose is kept
  double min_rotation = 0.1;   // rad turned before another pose is kept (turning in place)
  size_t max_poses = 1000;     // oldest dropped beyond this

  /// Empty when valid, else "field: why".
  std::string validate() const;
};

class TrajectoryTrail {
 public:
  explicit TrajectoryTrail(const TrajectoryTrailConfig& config);

  /// Adds a pose; returns true if it was kept. Non-finite poses are refused; a stamp before the
  /// last one clears the trail first.
  bool add(const StampedPose2D& pose);
  const std::deque<StampedPose2D>& poses() const { return poses_; }
  /// Times the trail started over because time went back.
  size_t restarts() const { return restarts_; }

 private:
  TrajectoryTrailConfig config_;
  std::deque<StampedPose2D> poses_;
  double last_t_ = 0.0;
  bool have_last_ = false;
  size_t restarts_ = 0;
};

}  // namespace wheelchair_nav
