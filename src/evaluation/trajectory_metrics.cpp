#include "wheelchair_nav/evaluation/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wheelchair_nav {

namespace {

constexpr double kRadToDeg = 57.29577951308232;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isFinite(const StampedPose2D& s) {
  return std::isfinite(s.t) && std::isfinite(s.pose.x) && std::isfinite(s.pose.y) &&
         std::isfinite(s.pose.yaw);
}

/// Drops samples with non-finite fields and rejects decreasing stamps, naming the input index
/// so the user can find the bad line in their log.
std::vector<StampedPose2D> finiteTimeOrdered(const std::vector<StampedPose2D>& input,
                                             const char* name, int* nonfinite_skipped) {
  std::vector<StampedPose2D> kept;
  kept.reserve(input.size());
  std::size_t previous_index = 0;
  *nonfinite_skipped = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (!isFinite(input[i])) {
      ++*nonfinite_skipped;
      continue;
    }
    if (!kept.empty() && input[i].t < kept.back().t) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "evaluateTrajectory: " << name << " trajectory is not time-ordered: sample " << i
          << " has t=" << input[i].t << " < t=" << kept.back().t << " of sample "
          << previous_index;
      throw std::invalid_argument(msg.str());
    }
    kept.push_back(input[i]);
    previous_index = i;
  }
  return kept;
}

/// Ground truth with cumulative path length and absolute rotation at each sample, so both can be
/// read off at any time by the same linear interpolation that produces the interpolated pose.
struct TruthProfile {
  std::vector<StampedPose2D> poses;
  std::vector<double> distance;  // [m] from the first truth sample
  std::vector<double> rotation;  // [rad] sum of |d yaw| from the first truth sample
};

TruthProfile buildTruthProfile(std::vector<StampedPose2D> poses, const MotionCounting& counting) {
  const double distance_step = counting.distance_step_m;
  const double rotation_step = counting.rotation_step_deg * 3.14159265358979323846 / 180.0;
  TruthProfile profile;
  profile.distance.assign(poses.size(), 0.0);
  profile.rotation.assign(poses.size(), 0.0);
  if (!poses.empty()) {
    Pose2D distance_anchor = poses.front().pose;
    double rotation_anchor = poses.front().pose.yaw;
    double distance = 0.0, rotation = 0.0;
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const Pose2D& b = poses[k].pose;
      const double step = std::hypot(b.x - distance_anchor.x, b.y - distance_anchor.y);
      if (step >= distance_step) {
        distance += step;
        distance_anchor = b;
      }
      const double turn = std::abs(normalizeAngle(b.yaw - rotation_anchor));
      if (turn >= rotation_step) {
        rotation += turn;
        rotation_anchor = b.yaw;
      }
      profile.distance[k] = distance;
      profile.rotation[k] = rotation;
    }
  }
  profile.poses = std::move(poses);
  return profile;
}

/// Truth quantities at one estimate stamp.
struct TruthAt {
  Pose2D pose;
  double distance_m;
  double rotation_rad;
};

/// Requires poses.size() >= 2 and t inside the truth span. `segment` is a monotone search hint:
/// estimate stamps are non-decreasing, so the whole pass is linear.
TruthAt truthAt(const TruthProfile& profile, double t, std::size_t* segment) {
  const auto& poses = profile.poses;
  std::size_t k = *segment;
  while (k + 2 < poses.size() && poses[k + 1].t <= t) ++k;
  *segment = k;
  const double dt = poses[k + 1].t - poses[k].t;
  const double alpha = dt > 0.0 ? std::clamp((t - poses[k].t) / dt, 0.0, 1.0) : 1.0;
  TruthAt at;
  at.pose = interpolatePose(poses[k], poses[k + 1], t);
  at.distance_m = profile.distance[k] + alpha * (profile.distance[k + 1] - profile.distance[k]);
  at.rotation_rad = profile.rotation[k] + alpha * (profile.rotation[k + 1] - profile.rotation[k]);
  return at;
}

/// Position RMSE after the least-squares rotation + translation of `estimate` onto `truth`
/// (closed-form 2D Horn/Umeyama without scale).
double alignedPositionRmse(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth) {
  const double n = static_cast<double>(estimate.size());
  double ex = 0.0, ey = 0.0, gx = 0.0, gy = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    ex += estimate[i].x;
    ey += estimate[i].y;
    gx += truth[i].x;
    gy += truth[i].y;
  }
  ex /= n;
  ey /= n;
  gx /= n;
  gy /= n;
  // In 2D the optimal rotation angle is atan2 of the summed cross and dot products of the
  // centred point pairs; no SVD or reflection handling is needed.
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double ax = estimate[i].x - ex, ay = estimate[i].y - ey;
    const double bx = truth[i].x - gx, by = truth[i].y - gy;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  const double theta = std::atan2(cross, dot);
  const double c = std::cos(theta), s = std::sin(theta);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double ax = estimate[i].x - ex, ay = estimate[i].y - ey;
    const double rx = c * ax - s * ay - (truth[i].x - gx);
    const double ry = s * ax + c * ay - (truth[i].y - gy);
    sum_sq += rx * rx + ry * ry;
  }
  return std::sqrt(sum_sq / n);
}

}  // namespace

Pose2D interpolatePose(const StampedPose2D& a, const StampedPose2D& b, double t) {
  const double dt = b.t - a.t;
  if (!(dt > 0.0)) return b.pose;
  const double alpha = std::clamp((t - a.t) / dt, 0.0, 1.0);
  Pose2D p;
  p.x = a.pose.x + alpha * (b.pose.x - a.pose.x);
  p.y = a.pose.y + alpha * (b.pose.y - a.pose.y);
  p.yaw = normalizeAngle(a.pose.yaw + alpha * normalizeAngle(b.pose.yaw - a.pose.yaw));
  return p;
}

Evaluation evaluateTrajectory(const std::vector<StampedPose2D>& truth_in,
                              const std::vector<StampedPose2D>& estimate_in,
                              double rpe_segment_m, const MotionCounting& counting) {
  if (!(counting.distance_step_m >= 0.0) || !(counting.rotation_step_deg >= 0.0)) {
    throw std::invalid_argument("evaluateTrajectory: motion counting steps must be >= 0");
  }
  if (!(rpe_segment_m > 0.0) || !std::isfinite(rpe_segment_m)) {
    throw std::invalid_argument("evaluateTrajectory: rpe_segment_m must be positive and finite, got " +
                                std::to_string(rpe_segment_m));
  }
  Evaluation result;
  TrajectoryErrors& err = result.errors;

  const TruthProfile profile = buildTruthProfile(
      finiteTimeOrdered(truth_in, "truth", &err.truth_nonfinite_skipped), counting);
  const std::vector<StampedPose2D> estimate =
      finiteTimeOrdered(estimate_in, "estimate", &err.estimate_nonfinite_skipped);
  if (profile.poses.size() < 2) {
    throw std::invalid_argument("evaluateTrajectory: need at least 2 finite truth samples, got " +
                                std::to_string(profile.poses.size()));
  }
  const double truth_begin = profile.poses.front().t;
  const double truth_end = profile.poses.back().t;

  // Estimate samples inside the truth span, with the truth read off at their stamps.
  std::vector<StampedPose2D> raw;
  std::vector<TruthAt> at;
  std::size_t segment = 0;
  for (const StampedPose2D& s : estimate) {
    if (s.t < truth_begin || s.t > truth_end) {
      ++err.estimate_outside_truth;
      continue;
    }
    raw.push_back(s);
    at.push_back(truthAt(profile, s.t, &segment));
  }
  if (raw.size() < 2) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "evaluateTrajectory: need at least 2 estimate samples inside the truth time span ["
        << truth_begin << ", " << truth_end << "], got " << raw.size() << " (of "
        << estimate_in.size() << " given)";
    throw std::invalid_argument(msg.str());
  }
  const std::size_t n = raw.size();
  err.samples = static_cast<int>(n);

  // Both trajectories start at the same physical pose, so this transform maps the estimate's
  // frame into the truth frame.
  const Pose2D estimate_to_truth = at.front().pose * raw.front().pose.inverse();

  std::vector<Pose2D> aligned_poses(n), truth_poses(n);
  result.aligned_estimate.reserve(n);
  result.series.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2D aligned = estimate_to_truth * raw[i].pose;
    const Pose2D& true_pose = at[i].pose;
    aligned_poses[i] = aligned;
    truth_poses[i] = true_pose;
    result.aligned_estimate.push_back(StampedPose2D{raw[i].t, aligned});
    const double pos_err = std::hypot(aligned.x - true_pose.x, aligned.y - true_pose.y);
    const double heading_err = std::abs(normalizeAngle(aligned.yaw - true_pose.yaw)) * kRadToDeg;
    result.series.push_back(
        ErrorSample{raw[i].t, at[i].distance_m - at.front().distance_m, pos_err, heading_err});
    err.max_pos_err_m = std::max(err.max_pos_err_m, pos_err);
    err.max_heading_err_deg = std::max(err.max_heading_err_deg, heading_err);
  }

  err.distance_m = at.back().distance_m - at.front().distance_m;
  err.rotation_deg = (at.back().rotation_rad - at.front().rotation_rad) * kRadToDeg;
  err.final_pos_err_m = result.series.back().pos_err_m;
  err.heading_err_deg = result.series.back().heading_err_deg;
  err.pos_err_pct = err.distance_m > 0.0 ? 100.0 * err.final_pos_err_m / err.distance_m : kNaN;
  err.heading_err_pct =
      err.rotation_deg > 0.0 ? 100.0 * err.heading_err_deg / err.rotation_deg : kNaN;

  err.ate_rmse_m = alignedPositionRmse(aligned_poses, truth_poses);

  // Relative error; two pointers because truth distance is non-decreasing along the samples.
  double rpe_trans_sum = 0.0, rpe_rot_sum = 0.0;
  std::size_t j = 1;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    j = std::max(j, i + 1);
    while (j < n && at[j].distance_m - at[i].distance_m < rpe_segment_m) ++j;
    if (j == n) break;
    const double segment_length = at[j].distance_m - at[i].distance_m;
    const Pose2D true_motion = truth_poses[i].inverse() * truth_poses[j];
    const Pose2D est_motion = aligned_poses[i].inverse() * aligned_poses[j];
    const Pose2D motion_error = true_motion.inverse() * est_motion;
    rpe_trans_sum += std::hypot(motion_error.x, motion_error.y) / segment_length;
    rpe_rot_sum += std::abs(motion_error.yaw) * kRadToDeg / segment_length;
    ++err.rpe_segments;
  }
  err.rpe_trans_per_m = err.rpe_segments > 0 ? rpe_trans_sum / err.rpe_segments : kNaN;
  err.rpe_rot_deg_per_m = err.rpe_segments > 0 ? rpe_rot_sum / err.rpe_segments : kNaN;

  // Truth gaps only matter where they were interpolated across, i.e. inside the evaluated span.
  const double eval_begin = raw.front().t;
  const double eval_end = raw.back().t;
  for (std::size_t k = 0; k + 1 < profile.poses.size(); ++k) {
    const double t0 = profile.poses[k].t, t1 = profile.poses[k + 1].t;
    if (t1 <= eval_begin || t0 >= eval_end) continue;
    const double gap = t1 - t0;
    err.max_truth_gap_s = std::max(err.max_truth_gap_s, gap);
    if (gap > kTruthGapThresholdS) ++err.truth_gaps;
  }
  return result;
}

}  // namespace wheelchair_nav
