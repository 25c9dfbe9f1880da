#include "wheelchair_nav/evaluation/trajectory_trail.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

std::string TrajectoryTrailConfig::validate() const {
  if (!(min_distance >= 0.0) || !std::isfinite(min_distance)) return "min_distance: must be finite and >= 0";
  if (!(min_rotation >= 0.0) || !std::isfinite(min_rotation)) return "min_rotation: must be finite and >= 0";
  if (max_poses < 2) return "max_poses: must be >= 2";
  return "";
}

TrajectoryTrail::TrajectoryTrail(const TrajectoryTrailConfig& config) : config_(config) {
  const std::string why = config_.validate();
  if (!why.empty()) throw std::invalid_argument("TrajectoryTrail: " + why);
}

bool TrajectoryTrail::add(const StampedPose2D& s) {
  if (!std::isfinite(s.t) || !std::isfinite(s.pose.x) || !std::isfinite(s.pose.y) || !std::isfinite(s.pose.yaw))
    return false;
  if (have_last_ && s.t < last_t_) {
    poses_.clear();
    ++restarts_;
  }
  have_last_ = true;
  last_t_ = s.t;
  if (!poses_.empty()) {
    const Pose2D& last = poses_.back().pose;
    const double moved = std::hypot(s.pose.x - last.x, s.pose.y - last.y);
    const double turned = std::abs(std::remainder(s.pose.yaw - last.yaw, 2.0 * M_PI));
    if (moved < config_.min_distance && turned < config_.min_rotation) return false;
  }
  poses_.push_back(s);
  while (poses_.size() > config_.max_poses) poses_.pop_front();
  return true;
}

}  // namespace wheelchair_nav
