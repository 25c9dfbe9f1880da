#pragma once
// A fakenect recording of the simulated lab: the chair drives a scripted sequence of constant
// velocities (exact unicycle motion, no platform errors), one Kinect at its chair-profile mount
// renders the world with the Kinect noise model, and each frame goes into the dump as the raw
// 11-bit disparity a Kinect v1 sends (KinectDisparityModel, the one the driver converts back
// with). The known motion is returned, so a replay through the driver can be checked.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wheelchair_nav/sensors/kinect_depth.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"
#include "wheelchair_nav/common/pose2d.hpp"
#include "wheelchair_nav/simulation/world.hpp"

namespace wheelchair_nav {

/// The chair holds these velocities for `duration` seconds.
struct DriveSegment {
  double duration = 1.0;  ///< s
  double linear = 0.0;    ///< m/s
  double angular = 0.0;   ///< rad/s
};

struct SimulatedRecordingOptions {
  CameraMount camera;  ///< T_base_link from the chair profile; intrinsics: the driver's (kinectV1DepthIntrinsics)
  KinectDisparityModel disparity;
  double frame_rate = 30.0;  ///< Hz
  double start_time = 1000.0;  ///< s, the first frame's recording time
  std::vector<DriveSegment> script;
  std::optional<Pose2D> start;  ///< the base's first pose in the world; none: the world's start
  uint64_t seed = 1;
};

/// Renders the script (one frame at t = 0 and one per frame period to its end) into a dump in
/// `directory` and returns the base pose (world frame) of each frame, stamped with its
/// recording time. Throws std::invalid_argument for an empty script or absurd options,
/// std::runtime_error when the dump cannot be written.
std::vector<StampedPose2D> recordSimulatedFakenectDump(const World& world, const SimulatedRecordingOptions& options,
                                                       const std::string& directory);

/// The script "lead_in s still, then `drive` (v, w) for duration s, then lead_out s still", the
/// shape the fakenect rostest replays (the still ends frame the motion).
std::vector<DriveSegment> stillDriveStill(double lead_in, const DriveSegment& drive, double lead_out);

}  // namespace wheelchair_nav
