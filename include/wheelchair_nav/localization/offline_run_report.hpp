#pragma once
// calibrate_from_bag's lines and JSON about an offline run: its errors against the truth, the
// frames the frozen-frame gate refused, and which filter ran.
#include <string>

#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"

namespace wheelchair_nav {

/// "  <name> final ... m (... %), heading ... deg (... %), RPE ... m/m ... deg/m\n".
std::string offlineErrorsLine(const char* name, const TrajectoryErrors& e);

/// Keys final_pos_err_m, heading_err_deg, rpe_trans_per_m, rpe_rot_deg_per_m.
JsonObject offlineErrorsJson(const TrajectoryErrors& e);

/// " (and N refused as identical to the previous frame: ...)", or "" when the gate refused none.
std::string frozenFramesNote(const OfflineOdometryResult& r);

/// "V <source>, W model|calibrated, learning on|off": the covariances and the learning the run used.
std::string offlineFilterSummary(const IncrementEkfConfig& ekf, const EncoderModelConfig& m);

/// Keys measurement_covariance, encoder_covariance (as config/ekf_correction.yaml spells them)
/// and self_calibrate.
JsonObject offlineFilterJson(const IncrementEkfConfig& ekf, const EncoderModelConfig& m);

}  // namespace wheelchair_nav
