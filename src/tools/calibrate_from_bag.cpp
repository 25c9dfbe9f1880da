// Offline calibration from a recorded bag (paper V-A/B): searches the ICP parameters for the
// lowest drift against ground truth, then estimates the EKF's four covariance matrices from
// the encoder and ICP increment errors, and writes both as YAML the nodelets load.
//
//   calibrate_from_bag BAG [--chair F] [--icp-params F] [--icp-calibrated F] [--ekf-params F]
//                      [--encoder-params F] [--encoder-input wheel_encoders|joint_states] [--calibration F]
//                      [--search] [--search-frames N] [--budget-ms MS]
//                      [--window N] [--min-samples N] [--output-covariances F] [--output-icp F] [--json F]
//   calibrate_from_bag BAG --self-calibrate [--chair F] [--output-chair F] [--json F] [--truth-topic T] [...]
//
// The encoder readings are the bag's wheel_encoders, or with `input: joint_states` in
// --encoder-params (or --encoder-input joint_states) its sensor_msgs/JointState wheel positions
// (the joints `left_wheel_joint`, `right_wheel_joint` of --encoder-params), as encoder_odometry
// reads them. The camera's extrinsic may be on /tf_static or /tf (a driver's).
//
// --self-calibrate needs no ground truth: the bag goes through the offline ICP + EKF with the
// encoder self-calibration learning (as ekf_correction does online, its self_calibration_*
// keys from --ekf-params), starting from --chair's nominal wheelbase and loaded calibration;
// it prints the learned wheelbase scale, radius ratio and distance scale, and --output-chair
// writes a copy of --chair's profile with that calibration block. When the bag has ground
// truth, the same estimator fitted to the true increments (motion capture) is printed beside it
// (--truth-topic: its topic, default ground_truth; a topic the bag lacks: none).
//
// Every frame is registered, none dropped (offline). The search is a coordinate descent over
// stride, correspondence distance, iterations, convergence thresholds and keyframe policy on
// the first N frames (default 900, 30 s), scoring the ICP-only trajectory by its relative
// errors per metre against the encoders' (lower is better), among settings whose p95 time
// per frame stays within the budget (default 15 ms: the Kinect's 30 Hz on one core, online).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/common/chair_profile.hpp"
#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/ros/evaluation/bag_run_reader.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

struct Options {
  std::string bag;
  // Defaults: the package's config/ files (parseOptions).
  std::string icp_params, ekf_params, encoder_params;
  std::string chair;  // the chair profile
  std::string icp_calibrated, calibration;
  bool search = false;
  bool self_calibrate = false;
  std::string output_chair;
  std::string truth_topic = BagRunTopics().truth;
  std::string encoder_input;  // empty: --encoder-params' `input`
  size_t search_frames = 900;
  double budget_ms = 15.0;
  int window = 15;
  int min_samples = 30;
  std::string output_covariances, output_icp, json_path, steps_csv;
};

[[noreturn]] void usage(const char* message) {
  if (message) std::cerr << "calibrate_from_bag: " << message << "\n";
  std::cerr << "usage: calibrate_from_bag BAG [--chair F] [--icp-params F] [--icp-calibrated F|\"\"] [--ekf-params F] [--encoder-params F]\n"
               "         [--encoder-input wheel_encoders|joint_states]\n"
               "         [--calibration F] [--search] [--search-frames N] [--budget-ms MS] [--window N] [--min-samples N]\n"
               "         [--output-covariances F] [--output-icp F] [--json F]\n"
               "       calibrate_from_bag BAG --self-calibrate [--chair F] [--output-chair F] [--json F] [--truth-topic T] [--steps-csv F]\n"
               "         (the encoder calibration learned without ground truth; compared with motion capture when the bag has it)\n";
  std::exit(message ? 2 : 0);
}

Options parseOptions(int argc, char** argv) {
  Options o;
  const std::string config = packageDirectoryOrExit("calibrate_from_bag") + "/config/";
  o.icp_params = config + "icp_odometry.yaml";
  o.ekf_params = config + "ekf_correction.yaml";
  o.encoder_params = config + "encoder_odometry.yaml";
  o.chair = config + "chairs/paper.yaml";
  o.icp_calibrated = config + "icp_calibrated.yaml";
  o.calibration = config + "covariances_calibrated.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") usage(nullptr);
    if (arg == "--search") {
      o.search = true;
      continue;
    }
    if (arg == "--self-calibrate") {
      o.self_calibrate = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      if (!o.bag.empty()) usage("one bag only");
      o.bag = arg;
      continue;
    }
    if (i + 1 >= argc) usage(("missing value after " + arg).c_str());
    const std::string value = argv[++i];
    if (arg == "--icp-params") o.icp_params = value;
    else if (arg == "--icp-calibrated") o.icp_calibrated = value;
    else if (arg == "--ekf-params") o.ekf_params = value;
    else if (arg == "--encoder-params") o.encoder_params = value;
    else if (arg == "--chair") o.chair = value;
    else if (arg == "--calibration") o.calibration = value;
    else if (arg == "--search-frames") o.search_frames = std::stoul(value);
    else if (arg == "--budget-ms") o.budget_ms = std::stod(value);
    else if (arg == "--window") o.window = std::stoi(value);
    else if (arg == "--min-samples") o.min_samples = std::stoi(value);
    else if (arg == "--output-covariances") o.output_covariances = value;
    else if (arg == "--output-icp") o.output_icp = value;
    else if (arg == "--json") o.json_path = value;
    else if (arg == "--steps-csv") o.steps_csv = value;
    else if (arg == "--output-chair") o.output_chair = value;
    else if (arg == "--truth-topic") o.truth_topic = value;
    else if (arg == "--encoder-input") o.encoder_input = value;
    else usage(("unknown option " + arg).c_str());
  }
  if (o.bag.empty()) usage("no bag given");
  if (o.window < 1) usage("--window must be >= 1");
  if (!(o.budget_ms > 0.0)) usage("--budget-ms must be > 0");
  if (!o.encoder_input.empty() && o.encoder_input != "wheel_encoders" && o.encoder_input != "joint_states")
    usage("--encoder-input must be wheel_encoders or joint_states");
  if (o.self_calibrate && (o.search || !o.output_covariances.empty() || !o.output_icp.empty()))
    usage("--self-calibrate does not search ICP or estimate covariances (those need ground truth): "
          "drop --search, --output-covariances and --output-icp");
  if (!o.output_chair.empty() && !o.self_calibrate) usage("--output-chair needs --self-calibrate");
  return o;
}

/// One candidate of the search: its score and cost.
struct Trial {
  double score = INFINITY;  ///< ICP-only relative errors / the encoders' (translation + rotation)
  double ms_p95 = NAN;
  double rpe_trans = NAN, rpe_rot = NAN;
};

Trial evaluateIcp(const RecordedRun& run, const EncoderOdometryConfig& enc, const IcpConfig& icp,
                  const IncrementEkfConfig& ekf, size_t frames) {
  Trial t;
  OfflineOdometryOptions options;
  options.max_frames = frames;
  const OfflineOdometryResult r = runOfflineOdometry(run, enc, icp, ekf, options);
  t.ms_p95 = percentile(r.icp_ms, 0.95);
  const OfflineEvaluation e = evaluateOffline(run, r);
  t.rpe_trans = e.icp_only.rpe_trans_per_m;
  t.rpe_rot = e.icp_only.rpe_rot_deg_per_m;
  t.score = e.icp_only.rpe_trans_per_m / e.encoder.rpe_trans_per_m + e.icp_only.rpe_rot_deg_per_m / e.encoder.rpe_rot_deg_per_m;
  if (!std::isfinite(t.score)) t.score = INFINITY;
  return t;
}

/// One searched parameter: its name in icp_odometry.yaml, the values tried, and how to set it.
struct Dimension {
  std::string name;
  std::vector<double> values;
  std::function<void(IcpConfig&, double)> set;
  std::function<double(const IcpConfig&)> get;
};

std::vector<Dimension> searchDimensions() {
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

IcpConfig searchIcp(const RecordedRun& run, const EncoderOdometryConfig& enc, IcpConfig best,
                    const IncrementEkfConfig& ekf, const Options& o, std::ostream& log) {
  Trial best_trial = evaluateIcp(run, enc, best, ekf, o.search_frames);
  log << "search on " << std::min(o.search_frames, run.frames.size()) << " frames, budget p95 <= " << o.budget_ms
      << " ms; start: score " << best_trial.score << ", p95 " << best_trial.ms_p95 << " ms\n";
  for (const Dimension& d : searchDimensions()) {
    const double current = d.get(best);
    for (double v : d.values) {
      if (v == current) continue;
      IcpConfig candidate = best;
      d.set(candidate, v);
      if (!candidate.validate().empty()) continue;
      const Trial t = evaluateIcp(run, enc, candidate, ekf, o.search_frames);
      const bool within = t.ms_p95 <= o.budget_ms;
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

void writeIcpYaml(const std::string& path, const IcpConfig& c, const std::string& source) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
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
}

std::string describe(const char* name, const TrajectoryErrors& e) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-12s final %.3f m (%.2f %%), heading %.2f deg (%.2f %%), RPE %.4f m/m %.3f deg/m\n",
                name, e.final_pos_err_m, e.pos_err_pct, e.heading_err_deg, e.heading_err_pct, e.rpe_trans_per_m,
                e.rpe_rot_deg_per_m);
  return line;
}

/// " (N frozen: ...)" when the frozen-frame gate refused frames, else "".
std::string frozenNote(const OfflineOdometryResult& r) {
  if (r.frozen_frames == 0) return "";
  return " (and " + std::to_string(r.frozen_frames) + " refused as identical to the previous frame: a frozen camera?)";
}

std::string errorsJson(const TrajectoryErrors& e) {
  std::ostringstream j;
  j << "{\"final_pos_err_m\": " << e.final_pos_err_m << ", \"heading_err_deg\": " << e.heading_err_deg
    << ", \"rpe_trans_per_m\": " << e.rpe_trans_per_m << ", \"rpe_rot_deg_per_m\": " << e.rpe_rot_deg_per_m << "}";
  return j.str();
}

/// "1.1144 +- 0.0012" with `digits` decimals.
std::string withSigma(double value, double sigma, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f +- %.*f", digits, value, digits, sigma);
  return text;
}

std::string calibrationJson(const OfflineSelfCalibrationStats& st) {
  const EncoderCalibration& c = st.estimate;
  std::ostringstream j;
  j.precision(8);
  j << "{\"converged\": " << (st.converged ? "true" : "false") << ", \"wheelbase_scale\": " << c.wheelbase_scale
    << ", \"wheelbase_scale_sigma\": " << c.wheelbase_scale_sigma << ", \"radius_ratio\": " << c.radiusRatio()
    << ", \"radius_ratio_sigma\": " << c.radius_ratio_sigma << ", \"distance_scale\": " << c.distanceScale()
    << ", \"distance_scale_sigma\": " << c.distance_scale_sigma << ", \"distance_fitted\": "
    << (st.distance_fitted ? "true" : "false") << ", \"left_radius_scale\": " << c.left_radius_scale
    << ", \"right_radius_scale\": " << c.right_radius_scale << ", \"observations\": " << st.observations
    << ", \"distance_observations\": " << st.distance_observations << ", \"outliers\": " << st.outliers
    << ", \"turning_rad\": " << st.turning_rad << ", \"straight_m\": " << st.straight_m << "}";
  return j.str();
}

/// --steps-csv: one row per increment (what the registration constrained, what the filter and
/// the learning made of it, the truth when the bag has it), to see where a room starves ICP.
void writeStepsCsv(const std::string& path, const OfflineOdometryResult& r) {
  std::ofstream out(path);
  out << "t0,t1,registered,icp_used,learned,constrained_directions,fraction_x,fraction_yaw,encoder_x,encoder_yaw,"
         "icp_x,icp_yaw,fused_x,fused_yaw,truth_x,truth_yaw,wheelbase_scale_in_use,mahalanobis2,noise_scale\n";
  out.precision(9);
  for (const OfflineStepTrace& s : r.steps) {
    out << s.t0 << ',' << s.t1 << ',' << s.registered << ',' << s.icp_used << ',' << s.learned << ','
        << s.constrained_directions << ',' << s.constrained_fraction[kIncX] << ',' << s.constrained_fraction[kIncYaw]
        << ',' << s.encoder[kIncX] << ',' << s.encoder[kIncYaw] << ',' << s.icp[kIncX] << ',' << s.icp[kIncYaw] << ','
        << s.fused[kIncX] << ',' << s.fused[kIncYaw] << ',';
    if (s.truth) out << (*s.truth)[kIncX] << ',' << (*s.truth)[kIncYaw];
    else out << ',';
    out << ',' << s.wheelbase_scale_in_use << ',' << s.mahalanobis2 << ',' << s.noise_scale << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// --self-calibrate: the learning over the bag, without ground truth; the motion-capture fit
/// beside it when the bag has truth. 0 when the learning converged (and --output-chair written).
int selfCalibrate(const Options& o, const RecordedRun& run, const ChairProfile& chair, const EncoderOdometryConfig& enc,
                  const IcpConfig& icp, const IncrementEkfConfig& ekf) {
  OfflineOdometryOptions options;
  EncoderModelConfig& m = options.encoder_model;
  m.self_calibrate = true;
  m.odometry = chair.has_calibration ? chair.calibration : EncoderCalibration{};
  m.learning.nominal_wheelbase_m = chair.wheelbase_m;
  // The keys ekf_correction reads from the same file.
  const YamlParamReader p(o.ekf_params);
  m.learning.min_turning_rad = p.get("self_calibration_min_turning", m.learning.min_turning_rad);
  m.learning.min_straight_m = p.get("self_calibration_min_straight", m.learning.min_straight_m);
  m.learning.max_wheelbase_sigma = p.get("self_calibration_max_wheelbase_sigma", m.learning.max_wheelbase_sigma);
  m.learning.min_constrained_fraction =
      p.get("self_calibration_min_constrained_fraction", m.learning.min_constrained_fraction);
  std::cout << "self-calibration from " << chair.name << " (" << chair.calibrationSummary() << "), nominal wheelbase "
            << chair.wheelbase_m << " m; ground truth " << (run.truth.size() >= 2 ? "only for the comparison" : "none")
            << "\n";

  const OfflineOdometryResult r = runOfflineOdometry(run, enc, icp, ekf, options);
  if (!o.steps_csv.empty()) writeStepsCsv(o.steps_csv, r);
  std::cout << "all " << r.frames << " frames" << frozenNote(r) << ", " << r.registered << " registered, " << r.fused_icp
            << " fused\n";
  const OfflineSelfCalibrationStats& learned = r.self_calibration_stats;
  size_t refused = 0;
  for (const auto& [why, count] : learned.refusals) refused += count;
  std::cout << "learned from " << learned.taken << " increments; not from " << refused << ":";
  for (const auto& [why, count] : learned.refusals) std::cout << " " << why << " x" << count << ";";
  std::cout << "\n";

  const bool have_truth = run.truth.size() >= 2 && !r.samples.empty();
  OfflineSelfCalibrationStats mocap;
  if (have_truth) {
    // The same estimator on the true increments: every figure observable.
    mocap = selfCalibrationStats(fitCalibrationToTruth(r.samples, m.learning, m.odometry));
    const OfflineEvaluation e = evaluateOffline(run, r);
    std::cout << describe("encoder", e.encoder) << describe("ICP+learning", e.fused);
  }
  const auto column = [](const OfflineSelfCalibrationStats& st, int row) -> std::string {
    const EncoderCalibration& c = st.estimate;
    switch (row) {
      case 0: return withSigma(c.wheelbase_scale, c.wheelbase_scale_sigma, 4);
      case 1: return withSigma(c.radiusRatio(), c.radius_ratio_sigma, 5);
      case 2: return withSigma(c.distanceScale(), c.distance_scale_sigma, 4) + (st.distance_fitted ? "" : " (assumed)");
      case 3: return std::to_string(st.observations) + " / " + std::to_string(st.distance_observations) + " / " +
                     std::to_string(st.outliers);
      case 4: {
        char text[64];
        std::snprintf(text, sizeof text, "%.1f rad / %.1f m", st.turning_rad, st.straight_m);
        return text;
      }
      default: return st.converged ? "yes" : "no";
    }
  };
  const char* rows[] = {"wheelbase scale", "radius ratio (R/L)", "distance scale", "obs turn/dist/outl",
                        "turning / straight", "converged"};
  std::printf("  %-20s %-28s %s\n", "", "self-calibration (ICP)", have_truth ? "motion capture (truth)" : "");
  for (int row = 0; row < 6; ++row)
    std::printf("  %-20s %-28s %s\n", rows[row], column(learned, row).c_str(), have_truth ? column(mocap, row).c_str() : "");
  std::fflush(stdout);

  if (!o.json_path.empty()) {
    std::ofstream j(o.json_path);
    j << "{\"mode\": \"self_calibrate\", \"frames\": " << r.frames << ", \"registered\": " << r.registered
      << ", \"fused\": " << r.fused_icp << ", \"self_calibration\": " << calibrationJson(learned)
      << ", \"motion_capture\": " << (have_truth ? calibrationJson(mocap) : std::string("null")) << "}\n";
    if (!j) throw std::runtime_error("cannot write " + o.json_path);
  }
  if (!r.self_calibration) {
    std::cerr << "calibrate_from_bag: the self-calibration did not converge on this bag (too little turning or "
                 "straight driving seen by ICP)"
              << (o.output_chair.empty() ? "" : "; nothing written") << "\n";
    return 1;
  }
  if (!o.output_chair.empty()) {
    if (o.output_chair != o.chair) {
      // A new profile: --chair's lines, then the calibration block.
      std::ifstream in(o.chair, std::ios::binary);
      std::ofstream out(o.output_chair, std::ios::binary);
      out << in.rdbuf();
      if (!in || !out) throw std::runtime_error("cannot copy " + o.chair + " to " + o.output_chair);
    }
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
    saveChairCalibration(o.output_chair, *r.self_calibration,
                         {{"source", "calibrate_from_bag --self-calibrate"}, {"bag", o.bag}, {"date", date},
                          {"observations", std::to_string(learned.observations)},
                          {"distance_observations", std::to_string(learned.distance_observations)},
                          {"outliers", std::to_string(learned.outliers)}});
    std::cout << "wrote " << o.output_chair << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseOptions(argc, argv);
  try {
    // As the nodelet: the chair facts from the chair profile, the rest from the parameters.
    const ChairProfile chair = loadChairProfile(o.chair);
    const YamlParamReader encoder_params(o.encoder_params);
    const EncoderOdometryConfig enc = readEncoderOdometryConfig(encoder_params, encoderOdometryConfigFromChair(chair));
    // As icp_odometry.launch loads them: the defaults, then the calibrated registration keys.
    IcpConfig icp = readIcpConfig(YamlParamReader(std::vector<std::string>{o.icp_params, o.icp_calibrated}));
    const IncrementEkfConfig ekf = readIncrementEkfConfig(YamlParamReader(o.ekf_params), nullptr, o.calibration);
    std::cout << "reading " << o.bag << " ...\n";
    BagRunTopics topics;
    topics.truth = o.truth_topic;
    // As encoder_odometry reads its readings: the same keys of the same file.
    topics.encoder_input = parseEncoderInput(
        o.encoder_input.empty() ? encoder_params.get<std::string>("input", "wheel_encoders") : o.encoder_input);
    topics.left_wheel_joint = encoder_params.get("left_wheel_joint", topics.left_wheel_joint);
    topics.right_wheel_joint = encoder_params.get("right_wheel_joint", topics.right_wheel_joint);
    topics.joint_ticks_per_revolution = static_cast<uint32_t>(chair.ticks_per_revolution);
    const RecordedRun run = readBagRun(o.bag, topics);
    const bool joint_states = topics.encoder_input == EncoderInput::kJointStates;
    std::cout << "  " << run.encoders.size() << " encoder readings (" << (joint_states ? topics.joint_states : topics.encoders)
              << "), " << run.frames.size() << " depth frames "
              << run.intrinsics.width << "x" << run.intrinsics.height << ", " << run.truth.size() << " truth poses\n";
    if (o.self_calibrate) return selfCalibrate(o, run, chair, enc, icp, ekf);
    if (run.truth.size() < 2)
      throw std::runtime_error(o.bag + ": no ground truth: nothing to calibrate against (--self-calibrate needs none)");

    if (o.search) icp = searchIcp(run, enc, icp, ekf, o, std::cout);

    const OfflineOdometryResult r = runOfflineOdometry(run, enc, icp, ekf);
    const OfflineEvaluation e = evaluateOffline(run, r);
    std::cout << "all " << r.frames << " frames" << frozenNote(r) << ", " << r.registered << " registered, " << r.fused_icp
              << " fused; ICP p50 " << percentile(r.icp_ms, 0.5) << " ms, p95 " << percentile(r.icp_ms, 0.95) << " ms\n"
              << describe("encoder", e.encoder) << describe("ICP alone", e.icp_only) << describe("ICP-updated", e.fused);

    CovarianceCalibrationOptions copt;
    copt.motion_rule = ekf.motion_rule;
    copt.include_bias = true;
    copt.window = o.window;
    copt.min_samples = o.min_samples;
    const CovarianceCalibration cal = calibrateMotionCovariances(r.samples, copt);
    std::cout << "covariances from " << r.samples.size() << " increments in windows of " << o.window << ": "
              << cal.encoder_translation.samples << " / " << cal.encoder_rotation.samples << " encoder, "
              << cal.icp_translation.samples << " / " << cal.icp_rotation.samples << " ICP (translation / rotation)\n";
    const auto sigma = [](const Matrix6d& m, int i) { return std::sqrt(m(i, i)); };
    const MotionCovariances& c = cal.covariances;
    std::printf("  sigma per increment: encoder yaw %.2f mrad (translating) %.2f mrad (turning); ICP yaw %.2f / %.2f mrad,"
                " ICP x %.2f / %.2f mm\n",
                1e3 * sigma(c.encoder_translation, kIncYaw), 1e3 * sigma(c.encoder_rotation, kIncYaw),
                1e3 * sigma(c.icp_translation, kIncYaw), 1e3 * sigma(c.icp_rotation, kIncYaw),
                1e3 * sigma(c.icp_translation, kIncX), 1e3 * sigma(c.icp_rotation, kIncX));
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d", std::gmtime(&now));
    const std::string source = std::string("bag ") + o.bag + ", " + stamp + ", window " + std::to_string(o.window);
    if (!o.output_covariances.empty()) {
      CovarianceMetadata meta;
      meta["source"] = "calibrate_from_bag: " + source;
      saveMotionCovariancesYaml(o.output_covariances, c, meta);
      std::cout << "wrote " << o.output_covariances << "\n";
    }
    if (!o.output_icp.empty()) {
      writeIcpYaml(o.output_icp, icp, source);
      std::cout << "wrote " << o.output_icp << "\n";
    }
    if (!o.json_path.empty()) {
      std::ofstream j(o.json_path);
      j << "{\"frames\": " << r.frames << ", \"registered\": " << r.registered << ", \"fused\": " << r.fused_icp
        << ", \"icp\": {\"ms_p50\": " << percentile(r.icp_ms, 0.5) << ", \"ms_p95\": " << percentile(r.icp_ms, 0.95) << "}"
        << ", \"encoder\": " << errorsJson(e.encoder) << ", \"icp_only\": " << errorsJson(e.icp_only)
        << ", \"fused\": " << errorsJson(e.fused) << "}\n";
    }
  } catch (const std::exception& ex) {
    std::cerr << "calibrate_from_bag: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
