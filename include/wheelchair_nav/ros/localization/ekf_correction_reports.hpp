#pragma once
// The EKF correction nodelet's messages and /diagnostics statuses, built from the core's
// results (OdometryCorrector's steps, the self-calibration), so the nodelet only wires them.
#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <utility>

#include "wheelchair_nav/IcpIncrement.h"
#include "wheelchair_nav/IncrementFusion.h"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"

namespace wheelchair_nav {

/// What the correction did so far, for /diagnostics.
struct EkfCorrectionStats {
  size_t fused = 0, rejected = 0, restarts = 0, initial_poses = 0;
  ros::Time last_fused, last_increment;
  std::string last_rejection, last_learning_refusal;
  size_t encoders_suspect = 0;
  ros::Time last_encoders_suspect;
  double last_mahalanobis2 = 0.0;
};

/// The "EKF correction" status: WARN while the encoders carry the pose alone (no ICP
/// increment, or none fused, within fallback_after), with a suspected encoder fault, or once
/// after a restart (`*reported_restarts` counts those reported).
void reportCorrection(diagnostic_updater::DiagnosticStatusWrapper& s, const EkfCorrectionStats& stats,
                      const ros::Time& now, double fallback_after, const ros::Time& last_publish,
                      size_t* reported_restarts);
/// The "Encoder self-calibration" status: the estimate, the geometry in use, what was learned.
void reportSelfCalibration(diagnostic_updater::DiagnosticStatusWrapper& s, const EncoderSelfCalibration& learned,
                           const EncoderCalibration& in_use, const std::string& last_refusal);

/// The ICP increment as the filter's measurement.
IcpMeasurement icpMeasurement(const IcpIncrement& msg);
/// The verdict on one ICP increment (ekf_correction/fusion).
IncrementFusion::Ptr fusionMessage(const IcpIncrement& icp, const CorrectionStep& step);

/// Empty when an initial pose can be used, else why not (no frame, not finite, no heading).
std::string initialPoseProblem(const geometry_msgs::PoseWithCovarianceStamped& msg);
/// T_map_base and its covariance (map axes) of an initial pose whose frame is at T_map_frame.
std::pair<Eigen::Isometry3d, Matrix6d> initialPoseIn(const geometry_msgs::PoseWithCovarianceStamped& msg,
                                                     const Eigen::Isometry3d& T_map_frame);

/// The odometry message moved into the map frame by map -> odom, with the correction's covariance.
nav_msgs::Odometry::Ptr correctedOdometry(const nav_msgs::Odometry& odom, const Eigen::Isometry3d& map_to_odom,
                                          const Matrix6d& covariance, const std::string& map_frame);

}  // namespace wheelchair_nav
