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
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/common/percentile.hpp"
#include "wheelchair_nav/evaluation/square_loop_path.hpp"
#include "wheelchair_nav/simulation/depth_renderer.hpp"
#include "wheelchair_nav/sensors/kinect_noise_model.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kCameraHeight = 1.0;
constexpr double kTurnCostMetresPerRad = 0.5;  // how turns in place share the frames with driving

struct Options {
  std::string world_path;  // default: the package's worlds/mocap_lab.yaml
  int frames = 300;
  std::string json_path;
};

Options parseOptions(int argc, char** argv) {
  Options options;
  options.world_path = packageDirectoryOrExit("bench_render") + "/worlds/mocap_lab.yaml";
  CommandLine("bench_render", "usage: bench_render [--world F] [--frames N] [--json F]\n")
      .option("--world", options.world_path)
      .option("--json", options.json_path)
      .option("--frames",
              [&](const std::string& value) {
                const std::optional<long> n = parseLong(value);
                if (!n || *n < 1 || *n > 1000000) throw UsageError("--frames needs a positive integer");
                options.frames = static_cast<int>(*n);
              })
      .parseOrExit(argc, argv);
  return options;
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
  for (const Pose2D& p : sampleKeyframePath(bothSquareLoopsKeyframes(), options.frames, kTurnCostMetresPerRad))
    cameras.push_back(forwardCameraPose(compose(world.start_pose, Eigen::Vector3d(p.x, p.y, p.yaw)), world.floor_z));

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
    JsonObject json;
    json.add("render_ms_p50", JsonValue::fixed(render_p50, 4))
        .add("render_ms_p95", JsonValue::fixed(render_p95, 4))
        .add("total_ms_p50", JsonValue::fixed(total_p50, 4))
        .add("total_ms_p95", JsonValue::fixed(total_p95, 4))
        .add("frames", n);
    if (!writeJsonFileOrReport("bench_render", options.json_path, json)) return 1;
  }
  return 0;
}
