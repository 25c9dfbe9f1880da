#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {

namespace {
/// Length of [t0, t1] in the EKF's covariance intervals, at least 1.
double intervalsOf(double t0, double t1, const IncrementEkfConfig& c) {
  return std::max(1.0, (t1 - t0) / c.covariance_interval_s);
}
/// The learned geometry replaces the one in use after this many more learned increments (it
/// changes slowly; re-solving for every frame would buy nothing).
constexpr size_t kRefreshEvery = 30;
}  // namespace

std::string EncoderModelConfig::validate() const {
  std::string problem = odometry.validate();
  if (!problem.empty()) return "odometry." + problem;
  problem = learning.validate();
  if (!problem.empty()) return "learning." + problem;
  if (modelled_noise) {
    problem = noise.validate();
    if (!problem.empty()) return "noise." + problem;
  }
  return "";
}

OdometryCorrector::OdometryCorrector(const IncrementEkfConfig& config, const EncoderModelConfig& model)
    : ekf_(config), model_(model), model_in_use_(model.odometry) {
  const std::string problem = model_.validate();
  if (!problem.empty()) throw std::invalid_argument("EncoderModelConfig: " + problem);
  if (model_.self_calibrate) calibration_.emplace(model_.learning, model_.odometry);
  if (model_.modelled_noise) noise_model_.emplace(model_.noise);
}

Vector6d OdometryCorrector::predicted(const Vector6d& encoder_increment, double t0, double t1) {
  onset_share_ = turn_onset_.share(std::copysign(encoder_increment.head<2>().norm(), encoder_increment[kIncX]),
                                   encoder_increment[kIncYaw], t0, t1);
  if (!calibration_) return encoder_increment;
  return recalibrateIncrement(encoder_increment, model_.learning.nominal_wheelbase_m, model_.odometry, model_in_use_,
                              onset_share_);
}

CorrectionStep OdometryCorrector::correct(double previous_stamp, double stamp, const IcpMeasurement& icp,
                                          const OdometryLookup& odom) {
  CorrectionStep step;
  if (initialised_ && stamp < last_stamp_) {
    reset();
    step.restarted = true;
  }
  if (pose_set_at_ && previous_stamp < *pose_set_at_) {
    step.superseded = true;
    return step;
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
      accumulator_.add(predictOver(
          predicted(incrementFromIsometry(odom_gap->inverse() * *odom_prev), fused_until_, previous_stamp),
          fused_until_, previous_stamp));
      step.bridged = true;
    }
  }
  step.encoder_increment = incrementFromIsometry(odom_prev->inverse() * *odom_curr);
  step.predicted_increment = predicted(step.encoder_increment, previous_stamp, stamp);
  predictOver(step.predicted_increment, previous_stamp, stamp);
  step.fused = ekf_.update(icp);
  accumulator_.add(step.fused);
  if (calibration_) learn(step, stamp - previous_stamp, icp);
  fused_until_ = stamp;
  last_stamp_ = stamp;
  map_to_odom_ = accumulator_.mapToOdom(*odom_curr);
  step.placed = true;
  return step;
}

FusionResult OdometryCorrector::predictOver(const Vector6d& increment, double t0, double t1) {
  if (!noise_model_) return ekf_.predict(increment, intervalsOf(t0, t1, ekf_.config()));
  // Not shorter than one covariance interval, as the calibrated W is never scaled below it.
  const double interval = std::max(t1 - t0, ekf_.config().covariance_interval_s);
  return ekf_.predictWith(increment, noise_model_->covariance(increment, interval, model_in_use_, onset_share_));
}

void OdometryCorrector::learn(CorrectionStep& step, double interval, const IcpMeasurement& icp) {
  // Only what the filter took without doubt (an inflated prediction means the encoders are
  // suspect), and of ICP's figures only those its view fixed without the encoders' say on
  // them: a turn seeing one wall teaches the wheelbase, not the distance; the floor alone
  // teaches nothing.
  const FusionResult& f = step.fused;
  IcpObservability observable;
  observable.yaw = f.axis_alone_sigma[kIncYaw] <= model_.learning.max_turn_sigma_rad;
  observable.distance = f.axis_alone_sigma[kIncX] <= model_.learning.max_distance_sigma_m;  // the distance is x
  Vector6d seen = icp.increment;
  if (observable.yaw) seen[kIncYaw] = f.axis_alone[kIncYaw];
  if (observable.distance) seen[kIncX] = f.axis_alone[kIncX];
  if (!f.icp_used) step.learning.refusal = "ICP increment not used";
  else if (f.encoders_suspect) step.learning.refusal = "encoders suspect";
  else if (step.bridged || step.restarted) step.learning.refusal = "after a gap";
  if (!step.learning.refusal.empty()) {
    calibration_->interrupt();
    return;
  }
  step.learning = calibration_->add(step.encoder_increment, seen, interval, observable, onset_share_);
  if (step.learning.learned && calibration_->taken() % kRefreshEvery == 0 && calibration_->converged())
    model_in_use_ = calibration_->estimate();
}

bool OdometryCorrector::setPose(double stamp, const Eigen::Isometry3d& T_map_base, const Matrix6d& map_covariance,
                                const OdometryLookup& odom) {
  if (!std::isfinite(stamp) || !T_map_base.matrix().allFinite() || !map_covariance.allFinite()) return false;
  const std::optional<Eigen::Isometry3d> T_odom_base = odom(stamp);
  if (!T_odom_base) return false;
  Eigen::Isometry3d pose = T_map_base;
  pose.linear() = Eigen::Quaterniond(T_map_base.linear()).normalized().toRotationMatrix();
  // Map axes -> the accumulator's body perturbation: the inverse of mapCovariance()'s rotation.
  Matrix6d G = Matrix6d::Zero();
  G.topLeftCorner<3, 3>() = pose.linear();
  G.bottomRightCorner<3, 3>() = pose.linear();
  const Matrix6d symmetric = 0.5 * (map_covariance + map_covariance.transpose());
  accumulator_.reset(pose, G.transpose() * symmetric * G);
  // The next increment is bridged from here with the encoders, as after any gap.
  initialised_ = true;
  fused_until_ = stamp;
  pose_set_at_ = stamp;
  map_to_odom_ = accumulator_.mapToOdom(*T_odom_base);
  return true;
}

void OdometryCorrector::reset() {
  ekf_.reset();
  accumulator_.reset();
  map_to_odom_ = Eigen::Isometry3d::Identity();
  initialised_ = false;
  fused_until_ = last_stamp_ = 0.0;
  pose_set_at_.reset();
  // Time went back (a looping bag replays what was learned already): the learning starts over
  // from the loaded geometry too, so that a replay gives the same answer every pass.
  model_in_use_ = model_.odometry;
  if (calibration_) calibration_->clear();
  turn_onset_.reset();
}

}  // namespace wheelchair_nav
