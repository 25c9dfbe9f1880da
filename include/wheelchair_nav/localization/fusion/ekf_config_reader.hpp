#pragma once
// The EKF correction's parameter names, shared by the nodelet (ROS parameters) and the offline
// tools (the same YAML read directly).
#include <exception>
#include <string>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"
#include "wheelchair_nav/localization/fusion/motion_type_rule_config_reader.hpp"
#include "wheelchair_nav/localization/fusion/odometry_corrector.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig(). `calibration_file` (the four covariance matrices) is read
/// from the parameter of that name unless `calibration_override` is non-empty. Keys not given
/// keep `e`'s values.
template <typename Params>
IncrementEkfConfig readIncrementEkfConfig(const Params& p, std::string* calibration_file = nullptr,
                                          const std::string& calibration_override = "",
                                          IncrementEkfConfig e = IncrementEkfConfig{}) {
  const std::string file = calibration_override.empty() ? p.template get<std::string>("calibration_file", "")
                                                        : calibration_override;
  if (!file.empty()) {
    try {
      e.covariances = loadMotionCovariancesYaml(file);
    } catch (const std::exception& ex) {
      p.fail("calibration_file", ex.what());
    }
  }
  if (calibration_file) *calibration_file = file;
  const std::string source =
      p.template get<std::string>("measurement_covariance", measurementCovarianceSourceName(e.measurement_covariance));
  if (!parseMeasurementCovarianceSource(source, &e.measurement_covariance))
    p.fail("measurement_covariance", "must be calibrated, registration or max, got '" + source + "'");
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, e, registration_covariance_scale, min_inlier_ratio, max_fitness, mahalanobis_gate,
                                 gate_probability, degeneracy_threshold, encoder_suspect_after, adaptive_noise,
                                 adaptive_window, adaptive_min_samples);
  const std::string fused = p.template get<std::string>("fused_directions", fusedDirectionsName(e.fused_directions));
  if (!parseFusedDirections(fused, &e.fused_directions))
    p.fail("fused_directions", "must be all or planar, got '" + fused + "'");
  e.covariance_interval_s = p.get("covariance_interval", e.covariance_interval_s);
  e.motion_rule = readMotionTypeRule(p, e.motion_rule);
  p.require(e.validate());
  return e;
}

/// The encoder model the prediction uses (EncoderModelConfig): the chair's facts from `chair`,
/// the learning's and the noise model's keys from `p`. Shared by the nodelet and
/// calibrate_from_bag, so that both read the same file alike.
template <typename Params>
EncoderModelConfig readEncoderModelConfig(const Params& p, const ChairProfile& chair, EncoderModelConfig m) {
  m.learning.nominal_wheelbase_m = chair.wheelbase_m;
  if (chair.has_calibration) m.odometry = chair.calibration;
  m.noise.nominal_wheelbase_m = chair.wheelbase_m;
  m.noise.wheel_radius_m = chair.wheel_radius_m;
  m.noise.ticks_per_revolution = chair.ticks_per_revolution;
  m.self_calibrate = p.get("self_calibrate", m.self_calibrate);
  m.learning.min_turning_rad = p.get("self_calibration_min_turning", m.learning.min_turning_rad);
  m.learning.min_straight_m = p.get("self_calibration_min_straight", m.learning.min_straight_m);
  m.learning.max_wheelbase_sigma = p.get("self_calibration_max_wheelbase_sigma", m.learning.max_wheelbase_sigma);
  m.learning.max_turn_sigma_rad = p.get("self_calibration_max_turn_sigma", m.learning.max_turn_sigma_rad);
  m.learning.max_distance_sigma_m = p.get("self_calibration_max_distance_sigma", m.learning.max_distance_sigma_m);
  const std::string w_source = p.template get<std::string>("encoder_covariance", m.encoderCovarianceName());
  if (w_source != "model" && w_source != "calibrated")
    p.fail("encoder_covariance", "must be calibrated or model, got '" + w_source + "'");
  m.modelled_noise = w_source == "model";
  EncoderNoiseModelConfig& n = m.noise;
  WHEELCHAIR_NAV_READ_PREFIXED(p, "encoder_noise_", n, wheel_noise_per_sqrt_m, wheelbase_scale_sigma, radius_ratio_sigma,
                               distance_scale_sigma, floor_sigma);
  n.turn_onset_sigma_rad = p.get("encoder_noise_turn_onset_sigma", n.turn_onset_sigma_rad);
  n.systematic_correlation_s = p.get("encoder_noise_systematic_correlation", n.systematic_correlation_s);
  if (m.modelled_noise) {
    const std::string problem = n.validate();  // "key: why", the key without its prefix
    const size_t colon = problem.find(": ");
    if (colon != std::string::npos) p.fail("encoder_noise_" + problem.substr(0, colon), problem.substr(colon + 2));
  }
  p.require(m.validate());
  return m;
}

/// The EKF correction nodelet's settings: the filter's, the self-calibration's, the node's own.
struct EkfCorrectionNodeConfig {
  // What the chair runs, where it differs from the filter's library defaults.
  EkfCorrectionNodeConfig() {
    ekf.adaptive_noise = true;             // the recent innovations set the level of W and V
    ekf.covariance_interval_s = 0.0333333;  // s: one 30 Hz frame, as config/ekf_correction.yaml writes it
    encoder_model.self_calibrate = true;
    // No fitted covariance: V from each registration, W from the encoder model.
    ekf.measurement_covariance = MeasurementCovarianceSource::kRegistration;
    encoder_model.modelled_noise = true;
  }
  IncrementEkfConfig ekf;
  std::string calibration_file;  // the four covariance matrices (offline calibration)
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double transform_tolerance = 0.1;   // s map -> odom is post-dated by, as amcl does
  double republish_period = 0.1;      // s: map -> odom is re-sent this often without ICP
  double fallback_after = 1.0;        // s without a fused ICP increment: "encoders only" in /diagnostics
  double initial_pose_timeout = 1.0;  // s an initialpose waits for tf (odometry) at its stamp
  // The chair profile: its nominal wheelbase and the calibration the encoder odometry loaded
  // from it; the self-calibration learns from there and saves into calibration_output.
  std::string chair_file;
  EncoderModelConfig encoder_model;
  std::string calibration_output;     // "" : the chair profile itself
  bool save_calibration_on_shutdown = false;
};

/// `Params` as for readIcpConfig() (config/ekf_correction.yaml's keys, chair_file and
/// calibration_file).
template <typename Params>
EkfCorrectionNodeConfig readEkfCorrectionNodeConfig(const Params& p) {
  EkfCorrectionNodeConfig c;
  c.ekf = readIncrementEkfConfig(p, &c.calibration_file, "", c.ekf);
  p.uniqueFrames({{"map_frame", c.map_frame}, {"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
  c.transform_tolerance = p.nonNegative("transform_tolerance", c.transform_tolerance);
  c.republish_period = p.positive("republish_period", c.republish_period);
  c.fallback_after = p.positive("fallback_after", c.fallback_after);
  c.initial_pose_timeout = p.positive("initial_pose_timeout", c.initial_pose_timeout);
  c.chair_file = p.template get<std::string>("chair_file", "");
  ChairProfile chair;  // without a file: the nominal chair, no calibration
  if (!c.chair_file.empty()) {
    try {
      chair = loadChairProfile(c.chair_file);
    } catch (const std::exception& e) {
      p.fail("chair_file", e.what());
    }
  }
  c.encoder_model = readEncoderModelConfig(p, chair, c.encoder_model);
  if (c.encoder_model.self_calibrate && c.chair_file.empty())
    p.fail("chair_file", "self_calibrate needs the chair profile (its nominal wheelbase, and where to save)");
  c.calibration_output = p.template get<std::string>("calibration_output", "");
  c.save_calibration_on_shutdown = p.get("save_calibration_on_shutdown", c.save_calibration_on_shutdown);
  return c;
}

}  // namespace wheelchair_nav
