#pragma once
// calibrate_from_bag --self-calibrate's output: the learned encoder calibration (and, when
// the run has ground truth, the motion-capture fit beside it) as a table and as JSON, and the
// chair profile written with it.
#include <string>

#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"

namespace wheelchair_nav {

/// A header line and one line per figure (wheelbase scale, radius ratio, distance scale,
/// observations, turning / straight driving, converged), the motion-capture column empty
/// when `motion_capture` is null.
std::string selfCalibrationTable(const OfflineSelfCalibrationStats& learned,
                                 const OfflineSelfCalibrationStats* motion_capture);

/// Keys converged, wheelbase_scale(_sigma), radius_ratio(_sigma), distance_scale(_sigma),
/// distance_fitted, left/right_radius_scale, observations, distance_observations, outliers,
/// turning_rad, straight_m; numbers with 8 significant digits.
JsonObject selfCalibrationJson(const OfflineSelfCalibrationStats& stats);

/// Writes `calibration` as the calibration block of the chair profile `output_path` (a copy of
/// `chair_path`'s lines unless the same file), with where it comes from (this tool, `bag`, the
/// UTC date, the observation counts of `learned`). Throws std::runtime_error on failure.
void saveSelfCalibratedChair(const std::string& chair_path, const std::string& output_path,
                             const EncoderCalibration& calibration, const OfflineSelfCalibrationStats& learned,
                             const std::string& bag);

}  // namespace wheelchair_nav
