#include "wheelchair_nav/localization/icp_parameter_search.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "wheelchair_nav/common/atomic_file.hpp"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"

namespace wheelchair_nav {

IcpSearchTrial evaluateIcpSettings(const RecordedRun& run, const EncoderOdometryConfig& encoder, const IcpConfig& icp,
                                   const IncrementEkfConfig& ekf, size_t frames) {
  IcpSearchTrial t;
  OfflineOdometryOptions options;
  options.max_frames = frames;
  const OfflineOdometryResult r = runOfflineOdometry(run, encoder, icp, ekf, options);
  t.ms_p95 = percentile(r.icp_ms, 0.95);
  const OfflineEvaluation e = evaluateOffline(run, r);
  t.rpe_trans = e.icp_only.rpe_trans_per_m;
  t.rpe_rot = e.icp_only.rpe_rot_deg_per_m;
  t.score = e.icp_only.rpe_trans_per_m / e.encoder.rpe_trans_per_m + e.icp_only.rpe_rot_deg_per_m / e.encoder.rpe_rot_deg_per_m;
  if (!std::isfinite(t.score)) t.score = INFINITY;
  return t;
}

std::vector<IcpSearchDimension> icpSearchDimensions() {
  return {
      {"stride", {2, 3, 4, 6}, [](IcpConfig& c, double v) { c.preprocess.stride = static_cast<int>(v); },
       [](const IcpConfig& c) { return double(c.preprocess.stride); }},
      {"max_correspondence_distance", {0.05, 0.1, 0.2}, [](IcpConfig& c, double v) { c.max_correspondence_distance_m = v; },
       [](const IcpConfig& c) { return c.max_correspondence_distance_m; }},
      {"max_iterations", {8, 15, 25}, [](IcpConfig& c, double v) { c.max_iterations = static_cast<int>(v); },
       [](const IcpConfig& c) { return double(c.max_iterations); }},
      {"convergence_translation", {1e-5, 1e-4, 1e-3}, [](IcpConfig& c, double v) { c.convergence_translation_m = v; c.convergence_rotation_rad = v; },
       [](const IcpConfig& c) { return c.convergence_translation_m; }},
      {"keyframe_distance", {0.1, 0.15, 0.3}, [](IcpConfig& c, double v) { c.keyframe_distance_m = v; },
       [](const IcpConfig& c) { return c.keyframe_distance_m; }},
      {"keyframe_angle_deg", {5, 8, 15}, [](IcpConfig& c, double v) { c.keyframe_angle_deg = v; },
       [](const IcpConfig& c) { return c.keyframe_angle_deg; }},
  };
}

IcpConfig searchIcpParameters(const RecordedRun& run, const EncoderOdometryConfig& encoder, IcpConfig best,
                              const IncrementEkfConfig& ekf, size_t frames, double budget_ms, std::ostream& log) {
  IcpSearchTrial best_trial = evaluateIcpSettings(run, encoder, best, ekf, frames);
  log << "search on " << std::min(frames, run.frames.size()) << " frames, budget p95 <= " << budget_ms
      << " ms; start: score " << best_trial.score << ", p95 " << best_trial.ms_p95 << " ms\n";
  for (const IcpSearchDimension& d : icpSearchDimensions()) {
    const double current = d.get(best);
    for (double v : d.values) {
      if (v == current) continue;
      IcpConfig candidate = best;
      d.set(candidate, v);
      if (!candidate.validate().empty()) continue;
      const IcpSearchTrial t = evaluateIcpSettings(run, encoder, candidate, ekf, frames);
      const bool within = t.ms_p95 <= budget_ms;
      const bool better = within && t.score < best_trial.score;
      char line[200];
      std::snprintf(line, sizeof line, "  %-28s %-8g score %.4f (rpe %.4f m/m, %.3f deg/m), p95 %5.1f ms%s\n",
                    d.name.c_str(), v, t.score, t.rpe_trans, t.rpe_rot, t.ms_p95,
                    better ? "  <- best" : (within ? "" : "  (over budget)"));
      log << line;
      if (better) {
        best = candidate;
        best_trial = t;
      }
    }
  }
  return best;
}

void writeIcpCalibrationYaml(const std::string& path, const IcpConfig& c, const std::string& source) {
  std::ostringstream f;
  f << "# ICP odometry parameters from calibrate_from_bag (" << source << ").\n"
    << "# Loaded after config/icp_odometry.yaml (icp_odometry.launch arg calibrated), overriding its keys.\n"
    << "method: " << toString(c.method) << "\n"
    << "min_range: " << c.preprocess.min_range_m << "\nmax_range: " << c.preprocess.max_range_m << "\n"
    << "downsample: " << toString(c.preprocess.downsample) << "\nstride: " << c.preprocess.stride << "\n"
    << "voxel_size: " << c.preprocess.voxel_size_m << "\ncompute_normals: " << (c.preprocess.compute_normals ? "true" : "false") << "\n"
    << "max_iterations: " << c.max_iterations << "\nmax_correspondence_distance: " << c.max_correspondence_distance_m << "\n"
    << "transformation_epsilon: " << c.transformation_epsilon << "\n"
    << "convergence_translation: " << c.convergence_translation_m << "\nconvergence_rotation: " << c.convergence_rotation_rad << "\n"
    << "min_inlier_ratio: " << c.min_inlier_ratio << "\nmin_correspondences: " << c.min_correspondences << "\n"
    << "target: " << toString(c.target) << "\nkeyframe_distance: " << c.keyframe_distance_m << "\n"
    << "keyframe_angle_deg: " << c.keyframe_angle_deg << "\n";
  writeFileAtomically(path, f.str());  // FileSaveError saying why
}

}  // namespace wheelchair_nav
