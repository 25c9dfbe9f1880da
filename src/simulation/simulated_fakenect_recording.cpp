#include "wheelchair_nav/simulation/simulated_fakenect_recording.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wheelchair_nav/sensors/fakenect_dump_writer.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"

namespace wheelchair_nav {

namespace {

/// Exact unicycle motion over dt at constant (v, w), in the pose's own frame.
Pose2D unicycleStep(double v, double w, double dt) {
  if (std::abs(w) < 1e-12) return Pose2D{v * dt, 0.0, 0.0};
  const double yaw = w * dt;
  return Pose2D{v / w * std::sin(yaw), v / w * (1.0 - std::cos(yaw)), yaw};
}

/// Where the script has taken the chair after t seconds, in its start frame.
Pose2D scriptedMotion(const std::vector<DriveSegment>& script, double t) {
  Pose2D pose;
  for (const DriveSegment& s : script) {
    if (t <= 0.0) break;
    const double dt = std::min(t, s.duration);
    pose = pose * unicycleStep(s.linear, s.angular, dt);
    t -= dt;
  }
  return pose;
}

}  // namespace

std::vector<DriveSegment> stillDriveStill(double lead_in, const DriveSegment& drive, double lead_out) {
  return {DriveSegment{lead_in, 0.0, 0.0}, drive, DriveSegment{lead_out, 0.0, 0.0}};
}

std::vector<StampedPose2D> recordSimulatedFakenectDump(const World& world, const SimulatedRecordingOptions& options,
                                                       const std::string& directory) {
  if (options.script.empty()) throw std::invalid_argument("simulated recording: empty script");
  if (!(options.frame_rate > 0.0) || !std::isfinite(options.frame_rate))
    throw std::invalid_argument("simulated recording: frame_rate must be finite and > 0");
  double total = 0.0;
  for (const DriveSegment& s : options.script) {
    if (!(s.duration >= 0.0) || !std::isfinite(s.duration) || !std::isfinite(s.linear) || !std::isfinite(s.angular))
      throw std::invalid_argument("simulated recording: segment durations must be >= 0 and velocities finite");
    total += s.duration;
  }
  const KinectDepthConverter check(options.disparity);  // throws for an unusable model
  (void)check;

  SimulatedKinect kinect(triangulateWorld(world), options.camera.intrinsics, options.camera.noise,
                         options.camera.T_base_link, options.seed);
  FakenectDumpWriter dump(directory);
  const double dt = 1.0 / options.frame_rate;
  const int frames = static_cast<int>(std::floor(total * options.frame_rate + 1e-9)) + 1;
  const Pose2D start =
      options.start ? *options.start : Pose2D{world.start_pose.x(), world.start_pose.y(), world.start_pose.z()};
  std::vector<StampedPose2D> truth;
  std::vector<uint16_t> raw;
  for (int k = 0; k < frames; ++k) {
    const double t = k * dt;
    const Pose2D pose = start * scriptedMotion(options.script, t);
    const std::vector<uint16_t>& mm = kinect.capture(pose);
    raw.resize(mm.size());
    for (size_t i = 0; i < mm.size(); ++i) raw[i] = mm[i] == 0 ? kKinectRawNoValue : options.disparity.raw(0.001 * mm[i]);
    // The device timestamp only passes through the replay: the frame's index.
    dump.addDepth(options.start_time + t, static_cast<uint32_t>(k), raw, options.camera.intrinsics.width,
                  options.camera.intrinsics.height);
    truth.push_back({options.start_time + t, pose});
  }
  return truth;
}

}  // namespace wheelchair_nav
