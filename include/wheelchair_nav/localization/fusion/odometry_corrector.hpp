#pragma once
// The correction loop of the ICP-updated odometry (paper IV-B), without ROS: each ICP increment
// is fused with the encoder increment over the same interval (eqs. 5-8) and accumulated into
// the corrected pose; intervals without an increment (dropped or failed clouds) are bridged
// with the encoders, so nothing is lost. Shared by the ekf_correction nodelet (odometry from
// tf) and the offline tools (odometry interpolated from a recording).
#include <Eigen/Geometry>
#include <functional>
#include <optional>

#include "wheelchair_nav/localization/encoder/encoder_self_calibration.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/localization/fusion/pose_accumulator.hpp"
#include "wheelchair_nav/localization/encoder/turn_onset.hpp"
#include "wheelchair_nav/localization/fusion/encoder_noise_model.hpp"

namespace wheelchair_nav {

/// T_odom_base at time t [s], or nothing when the odometry does not cover t.
using OdometryLookup = std::function<std::optional<Eigen::Isometry3d>(double t)>;

/// The encoder model the prediction uses, and whether it learns (EncoderSelfCalibration).
struct EncoderModelConfig {
  /// The geometry the odometry integrates with (the chair profile's loaded calibration).
  EncoderCalibration odometry;
  /// Learn the chair's systematic errors from the accepted registrations and predict with them.
  bool self_calibrate = false;
  EncoderSelfCalibrationConfig learning;  ///< its nominal_wheelbase_m is the profile's wheelbase
  /// W from the chair's model and how well its geometry is known (EncoderNoiseModel), per
  /// increment, instead of the calibrated matrices of IncrementEkfConfig::covariances.
  bool modelled_noise = false;
  EncoderNoiseModelConfig noise;
  /// "" when valid, else "name: why".
  std::string validate() const;
  /// Where W comes from, as config/ekf_correction.yaml's encoder_covariance spells it:
  /// "model" (modelled_noise) or "calibrated".
  const char* encoderCovarianceName() const { return modelled_noise ? "model" : "calibrated"; }
};

struct CorrectionStep {
  bool placed = false;     ///< false: the odometry did not cover both stamps; nothing changed
  bool restarted = false;  ///< the stamp went back (a looping bag): started over
  bool bridged = false;    ///< a gap before previous_stamp was filled with the encoders
  bool superseded = false; ///< it began before the pose given to setPose(): ignored (placed false)
  Vector6d encoder_increment = Vector6d::Zero();    ///< as the odometry integrated it
  Vector6d predicted_increment = Vector6d::Zero();  ///< on the learned geometry: the EKF's prediction
  FusionResult fused;
  SelfCalibrationVerdict learning;  ///< refusal "" and learned false when not self-calibrating
};

class OdometryCorrector {
 public:
  /// Throws std::invalid_argument with config.validate()'s message.
  explicit OdometryCorrector(const IncrementEkfConfig& config, const EncoderModelConfig& model = EncoderModelConfig());

  /// One ICP increment from previous_stamp to stamp (base frame, in `icp`).
  CorrectionStep correct(double previous_stamp, double stamp, const IcpMeasurement& icp, const OdometryLookup& odom);

  /// The chair is at T_map_base at `stamp` (a pose given from outside: rviz's 2D Pose Estimate,
  /// a known start), with `map_covariance` in geometry_msgs/PoseWithCovariance's convention
  /// (position along the map axes, then rotations about them). From there
  /// map -> odom = T_map_base * T_odom_base(stamp)^-1 and the next increments add to that pose;
  /// an increment that began before `stamp` is ignored, as it would move the pose given. The
  /// filter and the learning go on. False, nothing changed, when the odometry does not cover
  /// `stamp` or the pose or covariance is not finite.
  bool setPose(double stamp, const Eigen::Isometry3d& T_map_base, const Matrix6d& map_covariance,
               const OdometryLookup& odom);

  /// T_map_odom after the last correction (identity before the first).
  const Eigen::Isometry3d& mapToOdom() const { return map_to_odom_; }
  /// T_map_base at the last correction's stamp.
  const Eigen::Isometry3d& pose() const { return accumulator_.pose(); }
  Matrix6d mapCovariance() const { return accumulator_.mapCovariance(); }
  bool initialised() const { return initialised_; }
  /// Back to the start: the pose, the filter, the learning (a looping bag would learn twice).
  void reset();

  /// The geometry the prediction uses now (the odometry's until the learning converged).
  const EncoderCalibration& encoderModel() const { return model_in_use_; }
  /// The self-calibration, or nullptr when not learning.
  const EncoderSelfCalibration* selfCalibration() const { return calibration_ ? &*calibration_ : nullptr; }

 private:
  /// The prediction for the encoder increment over [t0, t1] (feeds the turn-onset tracker:
  /// call once per interval, in time order).
  Vector6d predicted(const Vector6d& encoder_increment, double t0, double t1);
  void learn(CorrectionStep& step, double interval, const IcpMeasurement& icp);
  /// The EKF's prediction of `increment` over [t0, t1], with the modelled or the calibrated W.
  FusionResult predictOver(const Vector6d& increment, double t0, double t1);

  IncrementEkf ekf_;
  EncoderModelConfig model_;
  EncoderCalibration model_in_use_;
  std::optional<EncoderSelfCalibration> calibration_;
  std::optional<EncoderNoiseModel> noise_model_;  ///< when modelled_noise
  TurnOnsetTracker turn_onset_;
  double onset_share_ = 0.0;  ///< of the last predicted interval
  PoseAccumulator accumulator_;
  Eigen::Isometry3d map_to_odom_ = Eigen::Isometry3d::Identity();
  bool initialised_ = false;
  double fused_until_ = 0.0;
  double last_stamp_ = 0.0;
  std::optional<double> pose_set_at_;  ///< the stamp of the pose setPose() gave
};

}  // namespace wheelchair_nav
