#include "wheelchair_nav/core/odometry_corrector.hpp"

#include <algorithm>

namespace wheelchair_nav {

namespace {
/// Length of [t0, t1] in the EKF's covariance intervals, at least 1.
double intervalsOf(double t0, double t1, const IncrementEkfConfig& c) {
  return std::max(1.0, (t1 - t0) / c.covariance_interval_s);
}
}  // namespace

CorrectionStep OdometryCorrector::correct(double previous_stamp, double stamp, const IcpMeasurement& icp,
                                          const OdometryLookup& odom) {
  CorrectionStep step;
  if (initialised_ && stamp < last_stamp_) {
    reset();
    step.restarted = true;
  }
  const std::optional<Eigen::Isometry3d> odom_prev = odom(previous_stamp);
  const std::optional<Eigen::Isometry3d> odom_curr = odom(stamp);
  if (!odom_prev || !odom_curr) return step;  // cannot place it; the next one will
  if (!initialised_) {
    // The corrected pose starts where the odometry is at the first increment's start.
    accumulator_.reset(*odom_prev);
    fused_until_ = previous_stamp;
    initialised_ = true;
  }
  if (previous_stamp != fused_until_) {
    const std::optional<Eigen::Isometry3d> odom_gap = odom(fused_until_);
    if (odom_gap) {
      accumulator_.add(ekf_.predict(incrementFromIsometry(odom_gap->inverse() * *odom_prev),
                                    intervalsOf(fused_until_, previous_stamp, ekf_.config())));
      step.bridged = true;
    }
  }
  step.encoder_increment = incrementFromIsometry(odom_prev->inverse() * *odom_curr);
  step.fused = ekf_.fuse(step.encoder_increment, icp, intervalsOf(previous_stamp, stamp, ekf_.config()));
  accumulator_.add(step.fused);
  fused_until_ = stamp;
  last_stamp_ = stamp;
  map_to_odom_ = accumulator_.mapToOdom(*odom_curr);
  step.placed = true;
  return step;
}

void OdometryCorrector::reset() {
  ekf_.reset();
  accumulator_.reset();
  map_to_odom_ = Eigen::Isometry3d::Identity();
  initialised_ = false;
  fused_until_ = last_stamp_ = 0.0;
}

}  // namespace wheelchair_nav
