#pragma once

#include <vector>

#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// Consecutive ground-truth samples further apart than this [s] are interpolated across but counted.
constexpr double kTruthGapThresholdS = 0.5;

/// Summary error figures of one estimated trajectory against ground truth.
/// Undefined ratios (e.g. a percentage of zero distance) are NaN.
struct TrajectoryErrors {
  double distance_m = 0.0;    ///< path length of the ground truth over the evaluated interval (5 mm steps: jitter does not count)
  double rotation_deg = 0.0;  ///< total absolute rotation of the ground truth (sum of |d yaw| in 0.5 deg steps: jitter does not count)
  double final_pos_err_m = 0.0;  ///< at the last common time
  double pos_err_pct = 0.0;      ///< 100 * final_pos_err_m / distance_m
  double max_pos_err_m = 0.0;
  double heading_err_deg = 0.0;  ///< |wrap(yaw_est - yaw_true)| at the last common time
  double heading_err_pct = 0.0;  ///< 100 * heading_err_deg / rotation_deg
  double max_heading_err_deg = 0.0;
  double ate_rmse_m = 0.0;  ///< position RMSE after the best SE(2) alignment (no scale), like evo's APE -a
  double rpe_trans_per_m = 0.0;    ///< mean relative translation error per metre of truth distance [m/m]
  double rpe_rot_deg_per_m = 0.0;  ///< mean relative rotation error per metre of truth distance [deg/m]
  int samples = 0;                 ///< estimate samples evaluated (finite and inside the truth's time span)

  // Diagnostics about the input; not part of the paper's figures.
  int rpe_segments = 0;             ///< relative-error segments averaged (0 -> RPE is NaN)
  int truth_gaps = 0;               ///< truth sample spacings > kTruthGapThresholdS inside the evaluated interval
  double max_truth_gap_s = 0.0;     ///< largest truth sample spacing inside the evaluated interval
  int truth_nonfinite_skipped = 0;  ///< truth samples dropped for NaN/inf fields
  int estimate_nonfinite_skipped = 0;  ///< estimate samples dropped for NaN/inf fields
  int estimate_outside_truth = 0;      ///< estimate samples dropped for lying outside the truth's time span
};

/// One point of the error-versus-distance curve (the paper's Fig. 7).
/// How the truth's path length and rotation are counted: only motion beyond these steps from
/// the last counted pose, so that motion-capture jitter and wheel-slip wobble over thousands of
/// samples do not add up to metres and tens of degrees. Zero counts every sample exactly.
struct MotionCounting {
  double distance_step_m = 0.005;
  double rotation_step_deg = 0.5;
};

struct ErrorSample {
  double t;                ///< estimate stamp [s]
  double distance_m;       ///< truth path length from the first evaluated stamp to t
  double pos_err_m;        ///< after start alignment
  double heading_err_deg;  ///< after start alignment, absolute
};

struct Evaluation {
  TrajectoryErrors errors;
  std::vector<ErrorSample> series;
  /// The evaluated estimate samples expressed in the truth frame after start alignment.
  std::vector<StampedPose2D> aligned_estimate;
};

/// Pose between two stamped poses at time t: linear in x, y and along the shortest arc in yaw.
/// t is clamped to [a.t, b.t]; equal stamps give b's pose.
Pose2D interpolatePose(const StampedPose2D& a, const StampedPose2D& b, double t);

/// Compares an estimate with ground truth.
///
/// Both trajectories must be time-ordered (non-decreasing stamps) after dropping samples with
/// non-finite fields; otherwise std::invalid_argument names the offending index. The estimate is
/// aligned to the truth by its first evaluated pose (both start at the same physical pose), the
/// truth is interpolated at every estimate stamp, and estimate samples outside the truth's time
/// span are ignored. Throws std::invalid_argument on fewer than 2 overlapping samples or a
/// non-positive rpe_segment_m.
///
/// RPE: for every evaluated sample i, the first later sample j with at least rpe_segment_m of
/// truth path between them closes a segment; the error of the relative motion i->j is divided by
/// that segment's truth path length and averaged over all segments.
Evaluation evaluateTrajectory(const std::vector<StampedPose2D>& truth,
                              const std::vector<StampedPose2D>& estimate,
                              double rpe_segment_m = 1.0, const MotionCounting& counting = {});

}  // namespace wheelchair_nav
