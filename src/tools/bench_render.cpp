// Benchmark of simulated Kinect v1 depth frames: rasterisation plus noise model, one thread.
//
//   bench_render [--world F] [--frames N] [--json F]
//
// Renders N (default 300) 640x480 frames from a camera 1 m above the floor looking forward
// along the clockwise and counter-clockwise 2 x 2 m square loops (turns in place included),
// applies the noise model and prints median and p95 times and the fraction of valid pixels.
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/simulation/depth_renderer.hpp"
#include "wheelchair_nav/sensors/kinect_noise_model.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCameraHeight = 1.0;
constexpr double kTurnCostMetresPerRad = 0.5;  // how turns in place share the frames with driving

struct Options {
  std::string world_path;  // default: the package's worlds/mocap_lab.yaml
  int frames = 300;
  std::string json_path;
};

[[noreturn]] void usage(const char* message) {
  if (message) std::cerr << "bench_render: " << message << "\n";
  std::cerr << "usage: bench_render [--world F] [--frames N] [--json F]\n";
  std::exit(message ? 2 : 0);
}

Options parseOptions(int argc, char** argv) {
  Options options;
  options.world_path = packageDirectoryOrExit("bench_render") + "/worlds/mocap_lab.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") usage(nullptr);
    if (i + 1 >= argc) usage(("missing value after " + arg).c_str());
    const std::string value = argv[++i];
    if (arg == "--world") {
      options.world_path = value;
    } else if (arg == "--json") {
      options.json_path = value;
    } else if (arg == "--frames") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (*end != '\0' || n < 1 || n > 1000000) usage("--frames needs a positive integer");
      options.frames = static_cast<int>(n);
    } else {
      usage(("unknown option " + arg).c_str());
    }
  }
  return options;
}

/// x, y, yaw keyframes of both square loops, starting at the origin facing +x.
std::vector<Eigen::Vector3d> squareLoopKeyframes() {
  std::vector<Eigen::Vector3d> keys;
  for (double turn : {-1.0, 1.0}) {  // -1: clockwise (right turns), +1: counter-clockwise
    Eigen::Vector3d pose(0.0, 0.0, 0.0);
    keys.push_back(pose);
    for (int side = 0; side < 4; ++side) {
      pose.x() += 2.0 * std::cos(pose.z());
      pose.y() += 2.0 * std::sin(pose.z());
      pose.x() = std::round(pose.x());
      pose.y() = std::round(pose.y());
      keys.push_back(pose);
      pose.z() += turn * 0.5 * kPi;
      keys.push_back(pose);
    }
  }
  return keys;
}

/// Base poses spread evenly (by driving distance plus weighted turning) over the keyframes.
std::vector<Eigen::Vector3d> samplePath(const std::vector<Eigen::Vector3d>& keys, int count) {
  std::vector<double> cost{0.0};
  for (size_t i = 1; i < keys.size(); ++i) {
    const Eigen::Vector3d d = keys[i] - keys[i - 1];
    cost.push_back(cost.back() + std::hypot(d.x(), d.y()) + kTurnCostMetresPerRad * std::abs(d.z()));
  }
  std::vector<Eigen::Vector3d> poses;
  size_t segment = 1;
  for (int i = 0; i < count; ++i) {
    const double s = cost.back() * i / count;
    while (segment + 1 < keys.size() && cost[segment] < s) ++segment;
    const double span = cost[segment] - cost[segment - 1];
    const double f = span > 0.0 ? (s - cost[segment - 1]) / span : 0.0;
    poses.push_back(keys[segment - 1] + f * (keys[segment] - keys[segment - 1]));
  }
  return poses;
}

/// Optical frame (z forward, x right, y down) of a forward camera on the base at `base`.
Eigen::Isometry3d forwardCameraPose(const Eigen::Vector3d& base, double floor_z) {
  Eigen::Matrix3d base_R_optical;
  base_R_optical.col(0) = -Eigen::Vector3d::UnitY();
  base_R_optical.col(1) = -Eigen::Vector3d::UnitZ();
  base_R_optical.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(base.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_R_optical;
  T.translation() = Eigen::Vector3d(base.x(), base.y(), floor_z + kCameraHeight);
  return T;
}

Eigen::Vector3d compose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return {a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(), a.z() + b.z()};
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  World world;
  try {
    world = loadWorldYaml(options.world_path);
  } catch (const std::exception& e) {
    std::cerr << "bench_render: " << e.what() << "\n";
    return 1;
  }
  const TriangleMesh mesh = triangulateWorld(world);
  const DepthRenderer renderer(mesh, CameraIntrinsics{});
  KinectNoiseModel noise(KinectNoiseParams{}, 42);

  std::vector<Eigen::Isometry3d> cameras;
  for (const Eigen::Vector3d& p : samplePath(squareLoopKeyframes(), options.frames))
    cameras.push_back(forwardCameraPose(compose(world.start_pose, p), world.floor_z));

  DepthFrame frame;
  std::vector<uint16_t> depth_mm;
  renderer.render(cameras.front(), frame);  // first call allocates: keep it out of the timing
  noise.apply(frame, depth_mm);

  using Clock = std::chrono::steady_clock;
  std::vector<double> render_ms, noise_ms, total_ms;
  double ideal_valid = 0.0, output_valid = 0.0;
  const double pixels = static_cast<double>(frame.depth.size());
  for (const Eigen::Isometry3d& camera : cameras) {
    const Clock::time_point t0 = Clock::now();
    renderer.render(camera, frame);
    const Clock::time_point t1 = Clock::now();
    noise.apply(frame, depth_mm);
    const Clock::time_point t2 = Clock::now();
    render_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    noise_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
    ideal_valid += std::count_if(frame.depth.begin(), frame.depth.end(), [](float z) { return z > 0.0f; }) / pixels;
    output_valid += std::count_if(depth_mm.begin(), depth_mm.end(), [](uint16_t mm) { return mm > 0; }) / pixels;
  }
  const int n = options.frames;
  const double total_p50 = percentile(total_ms, 0.5), total_p95 = percentile(total_ms, 0.95);
  const double render_p50 = percentile(render_ms, 0.5), render_p95 = percentile(render_ms, 0.95);

  std::printf("world '%s': %zu triangles\n", world.name.c_str(), mesh.triangles.size());
  std::printf("render+noise 640x480: median %.3f ms, p95 %.3f ms (%d frames, one thread)\n", total_p50, total_p95, n);
  std::printf("render only: median %.3f ms, p95 %.3f ms\n", render_p50, render_p95);
  std::printf("noise only:  median %.3f ms, p95 %.3f ms\n", percentile(noise_ms, 0.5), percentile(noise_ms, 0.95));
  std::printf("valid pixels: %.1f %% rendered (within %.0f m), %.1f %% after the Kinect model\n",
              100.0 * ideal_valid / n, renderer.maxRenderRange(), 100.0 * output_valid / n);

  if (!options.json_path.empty()) {
    std::ofstream json(options.json_path);
    if (!json) {
      std::cerr << "bench_render: cannot write " << options.json_path << "\n";
      return 1;
    }
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer),
                  "{\"render_ms_p50\": %.4f, \"render_ms_p95\": %.4f, \"total_ms_p50\": %.4f, "
                  "\"total_ms_p95\": %.4f, \"frames\": %d}\n",
                  render_p50, render_p95, total_p50, total_p95, n);
    json << buffer;
  }
  return 0;
}
