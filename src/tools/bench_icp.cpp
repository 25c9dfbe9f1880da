// Benchmark of the Kinect ICP odometry against PCL's stock registrations, one thread.
//
//   bench_icp [--frames N] [--json F] [--tum DIR] [--intrinsics fx,fy,cx,cy] [--seed S]
//             [--method icp,pcl_stock,pcl_gicp[,icp_keyframe,pcl_plane,prior]] [--write-tum DIR]
//
// Without --tum it renders N (default 150) consecutive 640x480 frames at 30 Hz from the
// simulated odometry Kinect (mocap_lab world, mount xyz (0.30, 0, 1.10), rpy (0, 0.20, 0),
// noise on) while the chair drives the first side of the clockwise 2 x 2 m square at
// 0.3 m/s and turns in place at 0.5 rad/s at its corner (60 % of the frames before it),
// then registers the same frames with every method, each seeded with the true motion
// perturbed like the uncalibrated encoders (rotation x 0.92, translation x 1.02). With
// --tum DIR it reads a TUM RGB-D sequence instead (identity prior; --frames limits it).
// --write-tum DIR also writes the frames used as a TUM RGB-D sequence (e.g. to replay the
// simulated run with identity priors through --tum). Method `prior` chains the priors alone.
// Per method: median and p95 time per frame (preprocessing included), drift of the chained
// increments at the end (% of the camera's path length, mm, deg) and failures.
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_odometry.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_writer.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameRate = 30.0;
constexpr double kLinearSpeed = 0.3;    // m/s
constexpr double kAngularSpeed = 0.5;   // rad/s
constexpr double kSide = 2.0;           // m
constexpr double kEncoderRotationScale = 0.92;
constexpr double kEncoderTranslationScale = 1.02;

struct Options {
  std::string world_path;  // the simulated lab: the package's worlds/mocap_lab.yaml
  int frames = 150;
  bool frames_given = false;
  std::string json_path;
  std::string tum_directory;
  CameraIntrinsics intrinsics;
  uint64_t seed = 1;
  std::vector<std::string> methods{"icp", "pcl_stock", "pcl_gicp"};
  std::string write_tum_directory;
};

[[noreturn]] void usage(const char* message) {
  if (message) std::cerr << "bench_icp: " << message << "\n";
  std::cerr << "usage: bench_icp [--frames N] [--json F] [--tum DIR] [--intrinsics fx,fy,cx,cy] [--seed S]\n"
               "                 [--method icp,pcl_stock,pcl_gicp,icp_keyframe,pcl_plane,prior] [--write-tum DIR]\n";
  std::exit(message ? 2 : 0);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, separator);) parts.push_back(part);
  return parts;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  options.world_path = packageDirectoryOrExit("bench_icp") + "/worlds/mocap_lab.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") usage(nullptr);
    if (i + 1 >= argc) usage(("missing value after " + arg).c_str());
    const std::string value = argv[++i];
    char* end = nullptr;
    if (arg == "--frames") {
      const long n = std::strtol(value.c_str(), &end, 10);
      if (*end != '\0' || n < 2 || n > 100000) usage("--frames needs an integer >= 2");
      options.frames = static_cast<int>(n);
      options.frames_given = true;
    } else if (arg == "--json") {
      options.json_path = value;
    } else if (arg == "--tum") {
      options.tum_directory = value;
    } else if (arg == "--write-tum") {
      options.write_tum_directory = value;
    } else if (arg == "--seed") {
      options.seed = std::strtoull(value.c_str(), &end, 10);
      if (*end != '\0') usage("--seed needs an integer");
    } else if (arg == "--intrinsics") {
      const std::vector<std::string> parts = split(value, ',');
      if (parts.size() != 4) usage("--intrinsics needs fx,fy,cx,cy");
      double v[4];
      for (int k = 0; k < 4; ++k) {
        v[k] = std::strtod(parts[k].c_str(), &end);
        if (*end != '\0' || !std::isfinite(v[k])) usage("--intrinsics needs four numbers");
      }
      options.intrinsics.fx = v[0];
      options.intrinsics.fy = v[1];
      options.intrinsics.cx = v[2];
      options.intrinsics.cy = v[3];
    } else if (arg == "--method") {
      options.methods = split(value, ',');
      for (const std::string& m : options.methods)
        if (m != "icp" && m != "icp_keyframe" && m != "pcl_stock" && m != "pcl_gicp" && m != "pcl_plane" && m != "prior")
          usage(("unknown method " + m).c_str());
    } else {
      usage(("unknown option " + arg).c_str());
    }
  }
  return options;
}

/// The same frames for every method: clouds, ground truth and the prior of each increment.
struct Recording {
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  std::vector<DepthImage> depth;
  std::vector<double> stamps;
  std::vector<Eigen::Isometry3d> T_world_camera;
  std::vector<Eigen::Isometry3d> priors;  ///< priors[i]: T_{i-1, i}; priors[0] unused
  std::string source;
};

/// Base pose along the clockwise square loop from (0, 0) facing +x, at time t [s].
Pose2D squareLoopPose(double t) {
  const double drive = kSide / kLinearSpeed;
  const double turn = 0.5 * kPi / kAngularSpeed;
  Pose2D pose;
  while (t > 0.0) {
    const double d = std::min(t, drive);
    pose = pose * Pose2D{kLinearSpeed * d, 0.0, 0.0};
    t -= d;
    if (t <= 0.0) break;
    const double r = std::min(t, turn);
    pose = pose * Pose2D{0.0, 0.0, -kAngularSpeed * r};
    t -= r;
  }
  return pose;
}

/// An increment as the uncalibrated encoders would see it, in the camera frame.
Eigen::Isometry3d encoderLikePrior(const Pose2D& base_from, const Pose2D& base_to, const Eigen::Isometry3d& T_base_optical) {
  const Pose2D delta = base_from.inverse() * base_to;
  const Pose2D perturbed{kEncoderTranslationScale * delta.x, kEncoderTranslationScale * delta.y,
                         kEncoderRotationScale * delta.yaw};
  return T_base_optical.inverse() * planarToIsometry(perturbed) * T_base_optical;
}

Recording recordSimulation(const Options& options) {
  const World world = loadWorldYaml(options.world_path);
  const Eigen::Isometry3d T_base_link = poseFromXyzRpy({0.30, 0.0, 1.10}, {0.0, 0.20, 0.0});
  CameraIntrinsics intrinsics = options.intrinsics;
  SimulatedKinect kinect(triangulateWorld(world), intrinsics, KinectNoiseParams{}, T_base_link, options.seed);
  const Pose2D start{world.start_pose.x(), world.start_pose.y(), world.start_pose.z()};
  const double t0 = std::max(0.0, kSide / kLinearSpeed - 0.6 * options.frames / kFrameRate);
  Recording recording;
  recording.source = "simulated mocap_lab, first corner of the clockwise square";
  Pose2D previous;
  for (int i = 0; i < options.frames; ++i) {
    const Pose2D base = start * squareLoopPose(t0 + i / kFrameRate);
    DepthImage depth;
    depth.width = intrinsics.width;
    depth.height = intrinsics.height;
    depth.units_per_metre = 1000.0;
    depth.values = kinect.capture(base);
    recording.clouds.push_back(depthImageToCloud(depth, intrinsics));
    recording.depth.push_back(depth);
    recording.stamps.push_back(t0 + i / kFrameRate);
    recording.T_world_camera.push_back(planarToIsometry(base) * kinect.baseToOptical());
    recording.priors.push_back(i == 0 ? Eigen::Isometry3d::Identity()
                                      : encoderLikePrior(previous, base, kinect.baseToOptical()));
    previous = base;
  }
  return recording;
}

Recording readTum(const Options& options) {
  const TumRgbdSequence sequence(options.tum_directory);
  Recording recording;
  recording.source = "TUM RGB-D sequence " + options.tum_directory;
  for (size_t i = 0; i < sequence.size(); ++i) {
    if (options.frames_given && static_cast<int>(recording.clouds.size()) >= options.frames) break;
    const TumRgbdFrame& frame = sequence.frame(i);
    if (!frame.has_ground_truth) continue;  // drift needs it for every frame used
    recording.depth.push_back(sequence.loadDepth(i));
    recording.clouds.push_back(depthImageToCloud(recording.depth.back(), options.intrinsics));
    recording.stamps.push_back(frame.stamp);
    recording.T_world_camera.push_back(frame.T_world_camera);
    recording.priors.push_back(Eigen::Isometry3d::Identity());
  }
  if (recording.clouds.size() < 2) throw std::runtime_error("fewer than two frames with ground truth in " + options.tum_directory);
  return recording;
}

struct MethodStats {
  std::string name;
  std::string description;
  double ms_p50 = 0.0, ms_p95 = 0.0, ms_max = 0.0;
  double drift_pct = 0.0, end_drift_mm = 0.0, end_drift_deg = 0.0;
  double path_m = 0.0;
  int failures = 0;
  double mean_iterations = 0.0;
  double mean_inlier_ratio = 0.0;
  double mean_source_points = 0.0;
  std::string first_failure;
};

IcpConfig configFor(const std::string& method, const CameraIntrinsics& intrinsics, std::string& description) {
  IcpConfig config;
  if (method == "icp" || method == "icp_keyframe") {
    // The launched stack's: icp_odometry.launch loads these two files, in this order.
    const std::string dir = packageDirectoryOrExit("bench_icp") + "/config/";
    config = readIcpConfig(YamlParamReader(std::vector<std::string>{dir + "icp_odometry.yaml", dir + "icp_calibrated.yaml"}));
  }
  if (method == "icp") {
    description = "this stack's default (config/icp_odometry.yaml: organised point-to-plane)";
  } else if (method == "icp_keyframe") {
    config.target = IcpTarget::kKeyframe;
    description = "this stack's default against keyframes";
  } else if (method == "pcl_stock") {
    config = IcpConfig::paperPointToPoint();
    description = "pcl::IterativeClosestPoint, voxel 2 cm, 5 cm, 50 iterations";
  } else if (method == "pcl_gicp") {
    config = IcpConfig::pclGeneralized();
    description = "pcl::GeneralizedIterativeClosestPoint, voxel 2 cm";
  } else {
    config = IcpConfig::pclPointToPlane();
    description = "pcl::IterativeClosestPointWithNormals, voxel 2 cm";
  }
  config.preprocess.intrinsics = intrinsics;
  return config;
}

/// Chains the priors alone: what the registrations are to improve on.
MethodStats runPrior(const Recording& recording) {
  MethodStats stats;
  stats.name = "prior";
  stats.description = "the priors chained, no registration";
  Eigen::Isometry3d estimate = recording.T_world_camera.front();
  for (size_t i = 1; i < recording.clouds.size(); ++i) {
    estimate = estimate * recording.priors[i];
    stats.path_m += (recording.T_world_camera[i].translation() - recording.T_world_camera[i - 1].translation()).norm();
  }
  const Eigen::Isometry3d& truth = recording.T_world_camera.back();
  stats.end_drift_mm = 1000.0 * (estimate.translation() - truth.translation()).norm();
  stats.end_drift_deg = Eigen::AngleAxisd(truth.linear().transpose() * estimate.linear()).angle() * 180.0 / kPi;
  stats.drift_pct = stats.path_m > 0.0 ? 0.1 * stats.end_drift_mm / stats.path_m : 0.0;
  return stats;
}

void writeTum(const std::string& directory, const Recording& recording) {
  TumRgbdWriter writer(directory);
  for (size_t i = 0; i < recording.depth.size(); ++i)
    writer.addFrame(recording.stamps[i], recording.depth[i], recording.T_world_camera[i]);
}

MethodStats runMethod(const std::string& method, const CameraIntrinsics& intrinsics, const Recording& recording) {
  if (method == "prior") return runPrior(recording);
  MethodStats stats;
  stats.name = method;
  IcpOdometry odometry(configFor(method, intrinsics, stats.description));
  std::vector<double> ms;
  Eigen::Isometry3d estimate = recording.T_world_camera.front();
  using Clock = std::chrono::steady_clock;
  for (size_t i = 0; i < recording.clouds.size(); ++i) {
    const Clock::time_point start = Clock::now();
    const RegistrationResult result = odometry.registerCloud(recording.clouds[i], recording.priors[i]);
    const double wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (i == 0) continue;
    ms.push_back(wall_ms - result.covariance_ms);  // PCL's methods: our extra covariance pass excluded
    estimate = estimate * result.T_prev_curr;      // the prior where registration failed
    if (!result.converged && stats.failures++ == 0) stats.first_failure = "frame " + std::to_string(i) + ": " + result.failure;
    stats.mean_iterations += result.iterations;
    stats.mean_inlier_ratio += result.inlier_ratio;
    stats.mean_source_points += static_cast<double>(result.source_points);
    stats.path_m += (recording.T_world_camera[i].translation() - recording.T_world_camera[i - 1].translation()).norm();
  }
  const double increments = static_cast<double>(ms.size());
  stats.mean_iterations /= increments;
  stats.mean_inlier_ratio /= increments;
  stats.mean_source_points /= increments;
  stats.ms_p50 = percentile(ms, 0.5);
  stats.ms_p95 = percentile(ms, 0.95);
  stats.ms_max = percentile(ms, 1.0);
  const Eigen::Isometry3d& truth = recording.T_world_camera.back();
  stats.end_drift_mm = 1000.0 * (estimate.translation() - truth.translation()).norm();
  stats.end_drift_deg = Eigen::AngleAxisd(truth.linear().transpose() * estimate.linear()).angle() * 180.0 / kPi;
  stats.drift_pct = stats.path_m > 0.0 ? 0.1 * stats.end_drift_mm / stats.path_m : 0.0;
  return stats;
}

std::string jsonObject(const MethodStats& s) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "{\"ms_p50\": %.4f, \"ms_p95\": %.4f, \"ms_max\": %.4f, \"drift_pct\": %.4f, \"end_drift_mm\": %.3f, "
                "\"end_drift_deg\": %.4f, \"failures\": %d, \"mean_iterations\": %.2f, \"mean_inlier_ratio\": %.4f, "
                "\"mean_source_points\": %.0f}",
                s.ms_p50, s.ms_p95, s.ms_max, s.drift_pct, s.end_drift_mm, s.end_drift_deg, s.failures,
                s.mean_iterations, s.mean_inlier_ratio, s.mean_source_points);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  // One thread: libgomp (linked in by PCL) reads OMP_NUM_THREADS when it loads, before main,
  // so set it and start again.
  if (!std::getenv("OMP_NUM_THREADS")) {
    setenv("OMP_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then carry on as we are
  }
  const Options options = parseOptions(argc, argv);
  Recording recording;
  try {
    recording = options.tum_directory.empty() ? recordSimulation(options) : readTum(options);
  } catch (const std::exception& e) {
    std::cerr << "bench_icp: " << e.what() << "\n";
    return 1;
  }
  if (!options.write_tum_directory.empty()) {
    try {
      writeTum(options.write_tum_directory, recording);
    } catch (const std::exception& e) {
      std::cerr << "bench_icp: " << e.what() << "\n";
      return 1;
    }
  }
  std::vector<MethodStats> all;
  for (const std::string& method : options.methods) {
    try {
      all.push_back(runMethod(method, options.intrinsics, recording));
    } catch (const std::exception& e) {
      std::cerr << "bench_icp: " << method << ": " << e.what() << "\n";
      return 1;
    }
  }
  const int frames = static_cast<int>(recording.clouds.size());
  std::printf("%s: %d frames, camera path %.3f m\n", recording.source.c_str(), frames, all.empty() ? 0.0 : all[0].path_m);
  std::printf("%-13s %8s %8s %8s %9s %9s %9s %5s %6s %6s  %s\n", "method", "ms_p50", "ms_p95", "ms_max", "drift_%",
              "end_mm", "end_deg", "fail", "iters", "inlier", "what");
  for (const MethodStats& s : all)
    std::printf("%-13s %8.2f %8.2f %8.2f %9.3f %9.2f %9.3f %5d %6.1f %6.3f  %s\n", s.name.c_str(), s.ms_p50, s.ms_p95,
                s.ms_max, s.drift_pct, s.end_drift_mm, s.end_drift_deg, s.failures, s.mean_iterations,
                s.mean_inlier_ratio, s.description.c_str());
  for (const MethodStats& s : all)
    if (!s.first_failure.empty()) std::printf("%s: first failure at %s\n", s.name.c_str(), s.first_failure.c_str());
  auto find = [&](const std::string& name) -> const MethodStats* {
    for (const MethodStats& s : all)
      if (s.name == name) return &s;
    return nullptr;
  };
  const MethodStats* icp = find("icp");
  const MethodStats* stock = find("pcl_stock");
  const MethodStats* gicp = find("pcl_gicp");
  double speedup_stock = 0.0, speedup_gicp = 0.0;
  if (icp && stock && icp->ms_p50 > 0.0) speedup_stock = stock->ms_p50 / icp->ms_p50;
  if (icp && gicp && icp->ms_p50 > 0.0) speedup_gicp = gicp->ms_p50 / icp->ms_p50;
  if (icp && stock) std::printf("speedup vs pcl_stock (p50): %.2fx\n", speedup_stock);
  if (icp && gicp)
    std::printf("speedup vs pcl_gicp (p50): %.2fx; drift vs pcl_gicp: %.2fx\n", speedup_gicp,
                gicp->drift_pct > 0.0 ? icp->drift_pct / gicp->drift_pct : 0.0);

  if (!options.json_path.empty()) {
    std::ofstream json(options.json_path);
    if (!json) {
      std::cerr << "bench_icp: cannot write " << options.json_path << "\n";
      return 1;
    }
    json << "{\n  \"frames\": " << frames;
    for (const MethodStats& s : all) json << ",\n  \"" << s.name << "\": " << jsonObject(s);
    char buffer[128];
    if (icp && stock) {
      std::snprintf(buffer, sizeof(buffer), ",\n  \"speedup_vs_pcl_stock\": %.4f", speedup_stock);
      json << buffer;
    }
    if (icp && gicp) {
      std::snprintf(buffer, sizeof(buffer), ",\n  \"speedup_vs_pcl_gicp\": %.4f", speedup_gicp);
      json << buffer;
    }
    json << "\n}\n";
  }
  return 0;
}
