#pragma once
// The EKF correction's parameter names, shared by the nodelet (ROS parameters) and the offline
// tools (the same YAML read directly).
#include <exception>
#include <string>

#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

namespace wheelchair_nav {

/// `Params` as for readIcpConfig(). `calibration_file` (the four covariance matrices) is read
/// from the parameter of that name unless `calibration_override` is non-empty.
template <typename Params>
IncrementEkfConfig readIncrementEkfConfig(const Params& p, std::string* calibration_file = nullptr,
                                          const std::string& calibration_override = "") {
  IncrementEkfConfig e;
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
  e.registration_covariance_scale = p.get("registration_covariance_scale", e.registration_covariance_scale);
  e.min_inlier_ratio = p.get("min_inlier_ratio", e.min_inlier_ratio);
  e.max_fitness = p.get("max_fitness", e.max_fitness);
  e.mahalanobis_gate = p.get("mahalanobis_gate", e.mahalanobis_gate);
  e.gate_probability = p.get("gate_probability", e.gate_probability);
  e.degeneracy_threshold = p.get("degeneracy_threshold", e.degeneracy_threshold);
  const std::string fused = p.template get<std::string>("fused_directions", fusedDirectionsName(e.fused_directions));
  if (!parseFusedDirections(fused, &e.fused_directions))
    p.fail("fused_directions", "must be all or planar, got '" + fused + "'");
  e.covariance_interval_s = p.get("covariance_interval", e.covariance_interval_s);
  e.encoder_suspect_after = p.get("encoder_suspect_after", e.encoder_suspect_after);
  e.adaptive_noise = p.get("adaptive_noise", e.adaptive_noise);
  e.adaptive_window = p.get("adaptive_window", e.adaptive_window);
  e.adaptive_min_samples = p.get("adaptive_min_samples", e.adaptive_min_samples);
  e.motion_rule.rotation_threshold_rad_per_m = p.get("rotation_threshold_rad_per_m", e.motion_rule.rotation_threshold_rad_per_m);
  e.motion_rule.min_rotation_rad = p.get("min_rotation_rad", e.motion_rule.min_rotation_rad);
  p.require(e.validate());
  return e;
}

}  // namespace wheelchair_nav
