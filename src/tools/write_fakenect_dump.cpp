// Writes a fakenect recording of the simulated lab, for replaying through the Kinect driver
// without a Kinect (FAKENECT_PATH=DIR; see launch/kinect.launch's fakenect arg).
//
//   write_fakenect_dump --out DIR [--world F] [--chair F] [--camera NAME] [--start X,Y,YAW]
//                       [--still S] [--linear V] [--angular W] [--drive S] [--rate HZ] [--seed N]
//                       [--truth F]
//
// The chair starts at X, Y, YAW (m, m, rad; default: the world's start), stands still for S s, drives at (V m/s, W rad/s) for --drive s, stands still again
// for S s; the camera NAME of the chair profile renders the world at the driver's factory
// intrinsics, encoded as the Kinect's 11-bit raw disparity. --truth writes the base pose of
// each frame (TUM format, recording times). Prints the frame count and the total motion.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/common/command_line.hpp"
#include "wheelchair_nav/simulation/simulated_fakenect_recording.hpp"
#include "wheelchair_nav/evaluation/tum_io.hpp"
#include "wheelchair_nav/simulation/world.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"

using namespace wheelchair_nav;

namespace {

struct Options {
  std::string out;
  std::string world;  // default: the package's worlds/mocap_lab.yaml
  std::string chair;  // default: the package's config/chairs/paper.yaml
  std::string camera = "odom_camera";
  std::string truth;
  std::optional<Pose2D> start;
  double still = 0.5, linear = 0.2, angular = 0.2, drive = 3.0, rate = 30.0;
  long seed = 1;
};

/// A finite number; otherwise UsageError "<option> needs a number".
double number(const std::string& option, const std::string& value) {
  const std::optional<double> v = parseDouble(value);
  if (!v || !std::isfinite(*v)) throw UsageError(option + " needs a number");
  return *v;
}

Pose2D pose(const std::string& option, const std::string& value) {
  Pose2D p;
  char tail = 0;
  if (std::sscanf(value.c_str(), "%lf,%lf,%lf%c", &p.x, &p.y, &p.yaw, &tail) != 3 || !std::isfinite(p.x) ||
      !std::isfinite(p.y) || !std::isfinite(p.yaw))
    throw UsageError(option + " needs X,Y,YAW");
  return p;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  const auto numberInto = [](const char* name, double& target) {
    return [name, &target](const std::string& value) { target = number(name, value); };
  };
  CommandLine line(
      "write_fakenect_dump",
      "usage: write_fakenect_dump --out DIR [--world F] [--chair F] [--camera NAME] [--start X,Y,YAW]\n"
      "                           [--still S] [--linear V] [--angular W] [--drive S] [--rate HZ] [--seed N]\n"
      "                           [--truth F]\n");
  line.option("--out", o.out)
      .option("--world", o.world)
      .option("--chair", o.chair)
      .option("--camera", o.camera)
      .option("--truth", o.truth)
      .option("--start", [&o](const std::string& value) { o.start = pose("--start", value); })
      .option("--still", numberInto("--still", o.still))
      .option("--linear", numberInto("--linear", o.linear))
      .option("--angular", numberInto("--angular", o.angular))
      .option("--drive", numberInto("--drive", o.drive))
      .option("--rate", numberInto("--rate", o.rate))
      .option("--seed", [&o](const std::string& value) { o.seed = static_cast<long>(number("--seed", value)); })
      .parseOrExit(argc, argv);
  if (o.out.empty()) line.fail("--out is required");
  if (o.world.empty() || o.chair.empty()) {
    const std::string package = packageDirectoryOrExit("write_fakenect_dump");
    if (o.world.empty()) o.world = package + "/worlds/mocap_lab.yaml";
    if (o.chair.empty()) o.chair = package + "/config/chairs/paper.yaml";
  }
  if (o.still < 0.0 || o.drive <= 0.0 || o.rate <= 0.0) line.fail("--still must be >= 0, --drive and --rate > 0");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseOptions(argc, argv);
  try {
    const World world = loadWorldYaml(o.world);
    const ChairProfile chair = loadChairProfile(o.chair);
    const CameraMount* mount = chair.camera(o.camera);
    if (!mount) throw std::runtime_error("the chair profile " + o.chair + " has no camera '" + o.camera + "'");
    SimulatedRecordingOptions options;
    options.camera = *mount;
    options.camera.intrinsics = kinectV1DepthIntrinsics();
    options.frame_rate = o.rate;
    options.seed = static_cast<uint64_t>(o.seed);
    options.start = o.start;
    options.script = stillDriveStill(o.still, DriveSegment{o.drive, o.linear, o.angular}, o.still);
    const std::vector<StampedPose2D> truth = recordSimulatedFakenectDump(world, options, o.out);
    if (!o.truth.empty()) writeTumTrajectory(o.truth, truth);
    const Pose2D motion = truth.front().pose.inverse() * truth.back().pose;
    std::printf("%zu frames in %s; motion in the start frame: x %.4f m, y %.4f m, yaw %.3f deg\n", truth.size(),
                o.out.c_str(), motion.x, motion.y, motion.yaw * 180.0 / M_PI);
  } catch (const std::exception& e) {
    std::cerr << "write_fakenect_dump: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
