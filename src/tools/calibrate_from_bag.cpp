// Offline calibration from a recorded bag (paper V-A/B): searches the ICP parameters for the
// lowest drift against ground truth, then estimates the EKF's four covariance matrices from
// the encoder and ICP increment errors, and writes both as YAML the nodelets load.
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
#include <iostream>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/localization/fusion/covariance_calibration.hpp"
#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/icp_parameter_search.hpp"
#include "wheelchair_nav/localization/offline_odometry.hpp"
#include "wheelchair_nav/localization/offline_run_report.hpp"
#include "wheelchair_nav/localization/offline_steps_csv.hpp"
#include "wheelchair_nav/localization/self_calibration_report.hpp"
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

Options parseOptions(int argc, char** argv) {
  Options o;
  const std::string config = packageDirectoryOrExit("calibrate_from_bag") + "/config/";
  o.icp_params = config + "icp_odometry.yaml";
  o.ekf_params = config + "ekf_correction.yaml";
  o.encoder_params = config + "encoder_odometry.yaml";
  o.chair = config + "chairs/paper.yaml";
  o.icp_calibrated = config + "icp_calibrated.yaml";
  o.calibration = config + "covariances_calibrated.yaml";
  CommandLine line(
      "calibrate_from_bag",
      "usage: calibrate_from_bag BAG [--chair F] [--icp-params F] [--icp-calibrated F|\"\"] [--ekf-params F] [--encoder-params F]\n"
      "         [--encoder-input wheel_encoders|joint_states]\n"
      "         [--calibration F] [--search] [--search-frames N] [--budget-ms MS] [--window N] [--min-samples N]\n"
      "         [--output-covariances F] [--output-icp F] [--json F]\n"
      "       calibrate_from_bag BAG --self-calibrate [--chair F] [--output-chair F] [--json F] [--truth-topic T] [--steps-csv F]\n"
      "         (the encoder calibration learned without ground truth; compared with motion capture when the bag has it)\n");
  line.flag("--search", o.search)
      .flag("--self-calibrate", o.self_calibrate)
      .positional([&o](const std::string& bag) {
        if (!o.bag.empty()) throw UsageError("one bag only");
        o.bag = bag;
      })
      .option("--icp-params", o.icp_params)
      .option("--icp-calibrated", o.icp_calibrated)
      .option("--ekf-params", o.ekf_params)
      .option("--encoder-params", o.encoder_params)
      .option("--chair", o.chair)
      .option("--calibration", o.calibration)
      .number("--search-frames", 1, 1e9, o.search_frames)
      .number("--budget-ms", 0, 1e9, o.budget_ms)
      .number("--window", 1, 1e9, o.window)
      .number("--min-samples", 1, 1e9, o.min_samples)
      .option("--output-covariances", o.output_covariances)
      .option("--output-icp", o.output_icp)
      .option("--json", o.json_path)
      .option("--steps-csv", o.steps_csv)
      .option("--output-chair", o.output_chair)
      .option("--truth-topic", o.truth_topic)
      .option("--encoder-input", o.encoder_input)
      .parseOrExit(argc, argv);
  if (o.bag.empty()) line.fail("no bag given");
  if (!(o.budget_ms > 0.0)) line.fail("--budget-ms must be > 0");
  if (!o.encoder_input.empty() && o.encoder_input != "wheel_encoders" && o.encoder_input != "joint_states")
    line.fail("--encoder-input must be wheel_encoders or joint_states");
  if (o.self_calibrate && (o.search || !o.output_covariances.empty() || !o.output_icp.empty()))
    line.fail("--self-calibrate does not search ICP or estimate covariances (those need ground truth): "
              "drop --search, --output-covariances and --output-icp");
  if (!o.output_chair.empty() && !o.self_calibrate) line.fail("--output-chair needs --self-calibrate");
  return o;
}

/// --self-calibrate: the learning over the bag, without ground truth; the motion-capture fit
/// beside it when the bag has truth. 0 when the learning converged (and --output-chair written).
int selfCalibrate(const Options& o, const RecordedRun& run, const ChairProfile& chair, const EncoderOdometryConfig& enc,
                  const IcpConfig& icp, const IncrementEkfConfig& ekf, OfflineOdometryOptions options) {
  EncoderModelConfig& m = options.encoder_model;
  m.self_calibrate = true;  // whatever the file says: learning is this mode's point
  std::cout << "self-calibration from " << chair.name << " (" << chair.calibrationSummary() << "), nominal wheelbase "
            << chair.wheelbase_m << " m; ground truth " << (run.truth.size() >= 2 ? "only for the comparison" : "none")
            << "\n";

  const OfflineOdometryResult r = runOfflineOdometry(run, enc, icp, ekf, options);
  if (!o.steps_csv.empty()) writeOfflineStepsCsv(o.steps_csv, r);
  std::cout << "all " << r.frames << " frames" << frozenFramesNote(r) << ", " << r.registered << " registered, " << r.fused_icp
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
    std::cout << offlineErrorsLine("encoder", e.encoder) << offlineErrorsLine("ICP+learning", e.fused);
  }
  std::fputs(selfCalibrationTable(learned, have_truth ? &mocap : nullptr).c_str(), stdout);
  std::fflush(stdout);

  if (!o.json_path.empty()) {
    JsonObject j;
    j.add("mode", "self_calibrate")
        .add("frames", r.frames)
        .add("registered", r.registered)
        .add("fused", r.fused_icp)
        .add("self_calibration", selfCalibrationJson(learned))
        .add("motion_capture", have_truth ? JsonValue(selfCalibrationJson(mocap)) : JsonValue::null());
    writeJsonFile(o.json_path, j);
  }
  if (!r.self_calibration) {
    std::cerr << "calibrate_from_bag: the self-calibration did not converge on this bag (too little turning or "
                 "straight driving seen by ICP)"
              << (o.output_chair.empty() ? "" : "; nothing written") << "\n";
    return 1;
  }
  if (!o.output_chair.empty()) {
    saveSelfCalibratedChair(o.chair, o.output_chair, *r.self_calibration, learned, o.bag);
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
    const YamlParamReader ekf_params(o.ekf_params);
    const IncrementEkfConfig ekf = readIncrementEkfConfig(ekf_params, nullptr, o.calibration);
    // The offline filter's encoder model as ekf_correction reads the same file: W
    // (encoder_covariance) and the learning (self_calibrate) beside the file's measurement
    // covariance, never a mix the node does not run.
    OfflineOdometryOptions filter;
    filter.encoder_model = readEncoderModelConfig(ekf_params, chair, filter.encoder_model);
    std::cout << "reading " << o.bag << " ...\n";
    BagRunTopics topics;
    topics.truth = o.truth_topic;
    // As encoder_odometry reads its readings: the same keys of the same file.
    topics.encoder_input = parseEncoderInput(
        o.encoder_input.empty() ? encoder_params.get<std::string>("input", "wheel_encoders") : o.encoder_input);
    encoder_params.differentNames("left_wheel_joint", topics.left_wheel_joint, "right_wheel_joint",
                                  topics.right_wheel_joint);  // as the nodelet checks them
    topics.joint_ticks_per_revolution = static_cast<uint32_t>(chair.ticks_per_revolution);
    const RecordedRun run = readBagRun(o.bag, topics);
    const bool joint_states = topics.encoder_input == EncoderInput::kJointStates;
    std::cout << "  " << run.encoders.size() << " encoder readings (" << (joint_states ? topics.joint_states : topics.encoders)
              << "), " << run.frames.size() << " depth frames "
              << run.intrinsics.width << "x" << run.intrinsics.height << ", " << run.truth.size() << " truth poses\n";
    if (o.self_calibrate) return selfCalibrate(o, run, chair, enc, icp, ekf, filter);
    if (run.truth.size() < 2)
      throw std::runtime_error(o.bag + ": no ground truth: nothing to calibrate against (--self-calibrate needs none)");

    if (o.search) icp = searchIcpParameters(run, enc, icp, ekf, o.search_frames, o.budget_ms, std::cout);

    std::cout << "the filter as ekf_correction runs it: " << offlineFilterSummary(ekf, filter.encoder_model) << "\n";
    const OfflineOdometryResult r = runOfflineOdometry(run, enc, icp, ekf, filter);
    const OfflineEvaluation e = evaluateOffline(run, r);
    std::cout << "all " << r.frames << " frames" << frozenFramesNote(r) << ", " << r.registered << " registered, " << r.fused_icp
              << " fused; ICP p50 " << percentile(r.icp_ms, 0.5) << " ms, p95 " << percentile(r.icp_ms, 0.95) << " ms\n"
              << offlineErrorsLine("encoder", e.encoder) << offlineErrorsLine("ICP alone", e.icp_only)
              << offlineErrorsLine("ICP-updated", e.fused);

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
      writeIcpCalibrationYaml(o.output_icp, icp, source);
      std::cout << "wrote " << o.output_icp << "\n";
    }
    if (!o.json_path.empty()) {
      JsonObject icp_times;
      icp_times.add("ms_p50", JsonValue::number(percentile(r.icp_ms, 0.5)))
          .add("ms_p95", JsonValue::number(percentile(r.icp_ms, 0.95)));
      JsonObject j;
      j.add("filter", offlineFilterJson(ekf, filter.encoder_model))
          .add("frames", r.frames)
          .add("registered", r.registered)
          .add("fused", r.fused_icp)
          .add("icp", icp_times)
          .add("encoder", offlineErrorsJson(e.encoder))
          .add("icp_only", offlineErrorsJson(e.icp_only))
          .add("fused", offlineErrorsJson(e.fused));
      writeJsonFile(o.json_path, j);
    }
  } catch (const std::exception& ex) {
    std::cerr << "calibrate_from_bag: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
