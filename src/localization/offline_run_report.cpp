#include "wheelchair_nav/localization/offline_run_report.hpp"

#include <cstdio>

namespace wheelchair_nav {

std::string offlineErrorsLine(const char* name, const TrajectoryErrors& e) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-12s final %.3f m (%.2f %%), heading %.2f deg (%.2f %%), RPE %.4f m/m %.3f deg/m\n",
                name, e.final_pos_err_m, e.pos_err_pct, e.heading_err_deg, e.heading_err_pct, e.rpe_trans_per_m,
                e.rpe_rot_deg_per_m);
  return line;
}

JsonObject offlineErrorsJson(const TrajectoryErrors& e) {
  JsonObject j;
  j.add("final_pos_err_m", JsonValue::number(e.final_pos_err_m))
      .add("heading_err_deg", JsonValue::number(e.heading_err_deg))
      .add("rpe_trans_per_m", JsonValue::number(e.rpe_trans_per_m))
      .add("rpe_rot_deg_per_m", JsonValue::number(e.rpe_rot_deg_per_m));
  return j;
}

std::string frozenFramesNote(const OfflineOdometryResult& r) {
  if (r.frozen_frames == 0) return "";
  return " (and " + std::to_string(r.frozen_frames) + " refused as identical to the previous frame: a frozen camera?)";
}

std::string offlineFilterSummary(const IncrementEkfConfig& ekf, const EncoderModelConfig& m) {
  return std::string("V ") + measurementCovarianceSourceName(ekf.measurement_covariance) + ", W " +
         m.encoderCovarianceName() + ", learning " + (m.self_calibrate ? "on" : "off");
}

JsonObject offlineFilterJson(const IncrementEkfConfig& ekf, const EncoderModelConfig& m) {
  JsonObject j;
  j.add("measurement_covariance", measurementCovarianceSourceName(ekf.measurement_covariance))
      .add("encoder_covariance", m.encoderCovarianceName())
      .add("self_calibrate", m.self_calibrate);
  return j;
}

}  // namespace wheelchair_nav
