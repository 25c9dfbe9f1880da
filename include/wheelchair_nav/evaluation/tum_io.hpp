#pragma once

#include <string>
#include <vector>

#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"

namespace wheelchair_nav {

/// Writes a TUM trajectory ("timestamp tx ty tz qx qy qz qw" per line, z = 0, quaternion about z),
/// readable by `evo_traj tum`. Throws std::runtime_error if the file cannot be written.
void writeTumTrajectory(const std::string& path, const std::vector<StampedPose2D>& trajectory);

/// Reads a TUM trajectory; '#' starts a comment, blank lines are skipped, z is ignored and yaw is
/// taken from the quaternion. Throws std::runtime_error naming the file and line number on an
/// unreadable file or a malformed line (wrong field count, non-numeric field, zero quaternion).
std::vector<StampedPose2D> readTumTrajectory(const std::string& path);

/// Writes the error-versus-distance series as CSV with header t,distance_m,pos_err_m,heading_err_deg.
void writeErrorSeriesCsv(const std::string& path, const std::vector<ErrorSample>& series);

/// JSON object with the paper's figures (keys: final_pos_err_m, pos_err_pct, max_pos_err_m,
/// heading_err_deg, heading_err_pct, max_heading_err_deg, ate_rmse_m, rpe_trans_per_m,
/// rpe_rot_deg_per_m, distance_m, rotation_deg, samples). NaN/inf become null.
/// indent > 0: one key per line indented by that many spaces; indent <= 0: a single line.
std::string trajectoryErrorsToJson(const TrajectoryErrors& errors, int indent = 2);

}  // namespace wheelchair_nav
