#include "wheelchair_nav/ros/localization/ekf_correction_reports.hpp"

#include <cmath>

#include "wheelchair_nav/ros/common/transform_conversions.hpp"

namespace wheelchair_nav {

void reportCorrection(diagnostic_updater::DiagnosticStatusWrapper& s, const EkfCorrectionStats& stats,
                      const ros::Time& now, double fallback_after, const ros::Time& last_publish,
                      size_t* reported_restarts) {
  const auto age = [&](const ros::Time& t) { return t.isZero() ? -1.0 : (now - t).toSec(); };
  const double since_fused = age(stats.last_fused), since_increment = age(stats.last_increment);
  using diagnostic_msgs::DiagnosticStatus;
  if (stats.last_increment.isZero())
    s.summary(DiagnosticStatus::WARN, "no ICP increments yet: encoders only (map -> odom held)");
  else if (since_increment > fallback_after)
    s.summaryf(DiagnosticStatus::WARN, "no ICP increment for %.1f s: encoders only (fallback)", since_increment);
  else if (stats.last_fused.isZero() || since_fused > fallback_after)
    s.summary(DiagnosticStatus::WARN, "ICP increments rejected: encoders only (fallback): " + stats.last_rejection);
  else if (!stats.last_encoders_suspect.isZero() && age(stats.last_encoders_suspect) <= fallback_after)
    s.summary(DiagnosticStatus::WARN, "encoder fault suspected (they disagree with every good registration): "
                                      "ICP corrects them");
  else if (stats.restarts > *reported_restarts)
    s.summary(DiagnosticStatus::WARN, "time went back (a looping bag?): the correction started over");
  else s.summary(DiagnosticStatus::OK, "correcting with ICP");
  *reported_restarts = stats.restarts;
  s.add("fallback to encoders", stats.last_fused.isZero() || since_fused > fallback_after);
  s.add("increments fused", stats.fused);
  s.add("increments rejected", stats.rejected);
  s.add("increments with the encoders suspect", stats.encoders_suspect);
  s.add("restarts (time went back)", stats.restarts);
  s.add("initial poses applied", stats.initial_poses);
  s.add("last fused increment age [s]", since_fused);
  s.add("last rejection", stats.last_rejection);
  s.add("last Mahalanobis distance^2", stats.last_mahalanobis2);
  s.add("map -> odom published age [s]", age(last_publish));
}

void reportSelfCalibration(diagnostic_updater::DiagnosticStatusWrapper& s, const EncoderSelfCalibration& learned,
                           const EncoderCalibration& in_use, const std::string& last_refusal) {
  using diagnostic_msgs::DiagnosticStatus;
  const EncoderCalibration estimate = learned.estimate();
  if (learned.converged()) s.summary(DiagnosticStatus::OK, "learned: " + describeCalibration(estimate));
  else s.summary(DiagnosticStatus::OK, "learning (the loaded calibration is used until it converges)");
  s.add("in use: wheelbase scale", in_use.wheelbase_scale);
  s.add("in use: radius ratio", in_use.radiusRatio());
  s.add("in use: distance scale", in_use.distanceScale());
  s.add("estimate: wheelbase scale", estimate.wheelbase_scale);
  s.add("estimate: wheelbase scale sigma", estimate.wheelbase_scale_sigma);
  s.add("estimate: radius ratio", estimate.radiusRatio());
  s.add("estimate: radius ratio sigma", estimate.radius_ratio_sigma);
  s.add("estimate: distance scale", estimate.distanceScale());
  s.add("estimate: distance scale sigma", estimate.distance_scale_sigma);
  s.add("estimate: turn-onset twist [deg]", estimate.turn_onset_yaw_rad * 180 / M_PI);
  s.add("estimate: turn-onset twist sigma [deg]", estimate.turn_onset_yaw_sigma * 180 / M_PI);
  s.add("observations learned (turn)", learned.observations());
  s.add("observations learned (distance)", learned.distanceObservations());
  s.add("observations refused as outliers", learned.outliers());
  s.add("turning seen [rad]", learned.turningRad());
  s.add("straight driving seen [m]", learned.straightM());
  s.add("distance scale fitted", learned.distanceFitted());
  s.add("last refusal", last_refusal);
}

IcpMeasurement icpMeasurement(const IcpIncrement& msg) {
  IcpMeasurement icp;
  icp.increment = incrementFromIsometry(toIsometry(msg.increment));
  icp.converged = msg.converged;
  icp.inlier_ratio = msg.inlier_ratio;
  icp.fitness = msg.fitness;
  icp.has_covariance = true;
  icp.covariance = toMatrix6(msg.covariance);
  icp.has_information = true;
  icp.information = toMatrix6(msg.information);
  return icp;
}

IncrementFusion::Ptr fusionMessage(const IcpIncrement& msg, const CorrectionStep& step) {
  const FusionResult& fused = step.fused;
  auto out = boost::make_shared<IncrementFusion>();
  out->header = msg.header;
  out->previous_stamp = msg.previous_stamp;
  out->encoder_increment = toTransformMsg(isometryFromIncrement(step.predicted_increment));
  out->icp_increment = msg.increment;
  out->fused_increment = toTransformMsg(isometryFromIncrement(fused.increment));
  out->motion = motionTypeName(fused.motion);
  out->icp_converged = msg.converged;
  out->icp_used = fused.icp_used;
  out->rejection = fused.rejection;
  out->mahalanobis2 = fused.mahalanobis2;
  out->constrained_directions = fused.constrained_directions;
  out->encoders_suspect = fused.encoders_suspect;
  return out;
}

std::string initialPoseProblem(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  const auto& p = msg.pose.pose;
  const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  const Eigen::Vector3d position(p.position.x, p.position.y, p.position.z);
  if (msg.header.frame_id.empty()) return "no frame_id";
  if (!position.allFinite() || !q.coeffs().allFinite()) return "pose not finite";
  if (q.norm() < 1e-6) return "all-zero orientation (a pose needs a heading)";
  if (!toMatrix6(msg.pose.covariance).allFinite()) return "covariance not finite";
  return "";
}

std::pair<Eigen::Isometry3d, Matrix6d> initialPoseIn(const geometry_msgs::PoseWithCovarianceStamped& m,
                                                     const Eigen::Isometry3d& T_map_frame) {
  Eigen::Isometry3d T_frame_base = Eigen::Isometry3d::Identity();
  T_frame_base.translation() = Eigen::Vector3d(m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z);
  const auto& o = m.pose.pose.orientation;
  T_frame_base.linear() = Eigen::Quaterniond(o.w, o.x, o.y, o.z).normalized().toRotationMatrix();
  // The covariance's axes turn with the frame: positions and rotations alike.
  Matrix6d G = Matrix6d::Zero();
  G.topLeftCorner<3, 3>() = G.bottomRightCorner<3, 3>() = T_map_frame.linear();
  const Matrix6d covariance = G * toMatrix6(m.pose.covariance) * G.transpose();
  return std::make_pair(T_map_frame * T_frame_base, covariance);
}

nav_msgs::Odometry::Ptr correctedOdometry(const nav_msgs::Odometry& odom, const Eigen::Isometry3d& map_to_odom,
                                          const Matrix6d& covariance, const std::string& map_frame) {
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  const auto& p = odom.pose.pose;
  T_odom_base.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T_odom_base.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
                             .normalized().toRotationMatrix();
  const Eigen::Isometry3d T_map_base = map_to_odom * T_odom_base;
  auto out = boost::make_shared<nav_msgs::Odometry>(odom);
  out->header.frame_id = map_frame;
  const geometry_msgs::Transform t = toTransformMsg(T_map_base);
  out->pose.pose.position.x = t.translation.x;
  out->pose.pose.position.y = t.translation.y;
  out->pose.pose.position.z = t.translation.z;
  out->pose.pose.orientation = t.rotation;
  toArray36(covariance, out->pose.covariance);
  return out;
}

}  // namespace wheelchair_nav
