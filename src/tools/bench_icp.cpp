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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/evaluation/registration_benchmark.hpp"
#include "wheelchair_nav/evaluation/square_loop_path.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_config_reader.hpp"
#include "wheelchair_nav/localization/icp/icp_odometry.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_sequence.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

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

Options parseOptions(int argc, char** argv) {
  Options options;
  options.world_path = packageDirectoryOrExit("bench_icp") + "/worlds/mocap_lab.yaml";
  CommandLine line("bench_icp",
                   "usage: bench_icp [--frames N] [--json F] [--tum DIR] [--intrinsics fx,fy,cx,cy] [--seed S]\n"
                   "                 [--method icp,pcl_stock,pcl_gicp,icp_keyframe,pcl_plane,prior] [--write-tum DIR]\n");
  line.option("--frames",
              [&](const std::string& value) {
                const std::optional<long> n = parseLong(value);
                if (!n || *n < 2 || *n > 100000) throw UsageError("--frames needs an integer >= 2");
                options.frames = static_cast<int>(*n);
                options.frames_given = true;
              })
      .option("--json", options.json_path)
      .option("--tum", options.tum_directory)
      .option("--write-tum", options.write_tum_directory)
      .option("--seed",
              [&](const std::string& value) {
                const std::optional<unsigned long long> seed = parseUnsigned(value);
                if (!seed) throw UsageError("--seed needs an integer");
                options.seed = *seed;
              })
      .option("--intrinsics",
              [&](const std::string& value) {
                const std::vector<std::string> parts = splitList(value, ',');
                if (parts.size() != 4) throw UsageError("--intrinsics needs fx,fy,cx,cy");
                double v[4];
                for (int k = 0; k < 4; ++k) {
                  const std::optional<double> x = parseDouble(parts[k]);
                  if (!x || !std::isfinite(*x)) throw UsageError("--intrinsics needs four numbers");
                  v[k] = *x;
                }
                options.intrinsics.fx = v[0];
                options.intrinsics.fy = v[1];
                options.intrinsics.cx = v[2];
                options.intrinsics.cy = v[3];
              })
      .option("--method", [&](const std::string& value) {
        options.methods = splitList(value, ',');
        for (const std::string& m : options.methods)
          if (m != "icp" && m != "icp_keyframe" && m != "pcl_stock" && m != "pcl_gicp" && m != "pcl_plane" && m != "prior")
            throw UsageError("unknown method " + m);
      });
  line.parseOrExit(argc, argv);
  return options;
}

using Recording = RegistrationFrames;
using MethodStats = RegistrationStats;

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
    const Pose2D base = start * clockwiseSquareLoopPose(t0 + i / kFrameRate, kSide, kLinearSpeed, kAngularSpeed);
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

MethodStats runMethod(const std::string& method, const CameraIntrinsics& intrinsics, const Recording& recording) {
  if (method == "prior") return chainPriors(recording);
  std::string description;
  MethodStats stats = benchmarkRegistration(configFor(method, intrinsics, description), recording);
  stats.name = method;
  stats.description = description;
  return stats;
}

JsonObject jsonObject(const MethodStats& s) {
  JsonObject o;
  o.add("ms_p50", JsonValue::fixed(s.ms_p50, 4))
      .add("ms_p95", JsonValue::fixed(s.ms_p95, 4))
      .add("ms_max", JsonValue::fixed(s.ms_max, 4))
      .add("drift_pct", JsonValue::fixed(s.drift_pct, 4))
      .add("end_drift_mm", JsonValue::fixed(s.end_drift_mm, 3))
      .add("end_drift_deg", JsonValue::fixed(s.end_drift_deg, 4))
      .add("failures", s.failures)
      .add("mean_iterations", JsonValue::fixed(s.mean_iterations, 2))
      .add("mean_inlier_ratio", JsonValue::fixed(s.mean_inlier_ratio, 4))
      .add("mean_source_points", JsonValue::fixed(s.mean_source_points, 0));
  return o;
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
    recording = options.tum_directory.empty()
                    ? recordSimulation(options)
                    : readTumRegistrationFrames(options.tum_directory, options.intrinsics,
                                                options.frames_given ? std::optional<int>(options.frames) : std::nullopt);
  } catch (const std::exception& e) {
    std::cerr << "bench_icp: " << e.what() << "\n";
    return 1;
  }
  if (!options.write_tum_directory.empty()) {
    try {
      writeTumRegistrationFrames(options.write_tum_directory, recording);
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
    JsonObject json;
    json.add("frames", frames);
    for (const MethodStats& s : all) json.add(s.name, jsonObject(s));
    if (icp && stock) json.add("speedup_vs_pcl_stock", JsonValue::fixed(speedup_stock, 4));
    if (icp && gicp) json.add("speedup_vs_pcl_gicp", JsonValue::fixed(speedup_gicp, 4));
    if (!writeJsonFileOrReport("bench_icp", options.json_path, json, true)) return 1;
  }
  return 0;
}
