#pragma once
// One chair's profile (config/chairs/<name>.yaml): what the software is told about the chair,
// as its user measured it, read by every node that needs chair facts: the nominal wheel
// geometry and encoders (encoder odometry), the Kinect mounts (tf_static, the URDF), the
// controller's limits, and the learned encoder calibration once the self-calibration wrote
// one. The simulator's "true" platform (config/platform_*.yaml, PlatformModel) is a separate
// file: what the floor does, which the software never sees.
#include <map>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/encoder/encoder_calibration.hpp"
#include "wheelchair_nav/sensors/camera_mount.hpp"

namespace wheelchair_nav {

/// The rotate-then-translate controller's limits for this chair (the `controller:` map).
struct ChairControllerLimits {
  double max_linear_velocity = 0.3;       ///< m/s, in (0, 2]
  double max_angular_velocity = 0.5;      ///< rad/s, in (0, 3]
  double max_linear_acceleration = 0.3;   ///< m/s^2, in [0.01, 3]
  double max_angular_acceleration = 0.8;  ///< rad/s^2, in [0.01, 6]
};

struct ChairProfile {
  std::string name;
  double wheel_radius_m = kNominalWheelRadiusM;  ///< nominal
  double wheelbase_m = kNominalWheelbaseM;       ///< nominal, in [kMinWheelbaseM, kMaxWheelbaseM]
  int ticks_per_revolution = 0;  ///< 0: from each message
  int counter_bits = 32;         ///< width of the hardware counters
  /// The Kinect mounts (`<name>_link` in base_link); intrinsics and noise are the defaults
  /// (a real camera's come with its camera_info).
  std::vector<CameraMount> cameras;
  ChairControllerLimits controller;
  bool has_calibration = false;  ///< false: the nominal geometry
  EncoderCalibration calibration;
  std::map<std::string, std::string> calibration_metadata;  ///< e.g. source, date

  /// The effective geometry: nominal x the calibration's factors (nominal without one).
  double leftWheelRadius() const { return wheel_radius_m * (has_calibration ? calibration.left_radius_scale : 1.0); }
  double rightWheelRadius() const { return wheel_radius_m * (has_calibration ? calibration.right_radius_scale : 1.0); }
  double effectiveWheelbase() const { return wheelbase_m * (has_calibration ? calibration.wheelbase_scale : 1.0); }
  /// The mount called `name`, or nullptr.
  const CameraMount* camera(const std::string& name) const;
  /// One line for logs: "nominal geometry" or the factors and the metadata.
  std::string calibrationSummary() const;

  /// Empty when valid, else "key: why" for the first bad value.
  std::string validate() const;
};

/// Reads a chair profile; throws std::runtime_error naming the file and the key (missing,
/// unknown, of the wrong type or out of range).
ChairProfile loadChairProfile(const std::string& path);
ChairProfile parseChairProfile(const std::string& yaml_text, const std::string& source = "<string>");

/// Rewrites only the `calibration:` block of the profile at `path` (always the file's last
/// block, after the marker comment line), keeping every line before it byte for byte; adds
/// the marker and the block when the file has none. Atomic (writeFileAtomically: a temporary
/// file, fsync'ed, renamed over the profile), and the result is checked to load before it
/// replaces the file. Throws std::runtime_error naming the file and why on failure (the file
/// is then unchanged).
void saveChairCalibration(const std::string& path, const EncoderCalibration& calibration,
                          const std::map<std::string, std::string>& metadata);

/// saveChairCalibration() into `output`, a copy of the profile at `chair_file` (the profile
/// itself when `output` is empty or the same path); as atomic: a failed save leaves an
/// existing `output` as it was.
void saveChairCalibrationAs(const std::string& chair_file, const std::string& output,
                            const EncoderCalibration& calibration, const std::map<std::string, std::string>& metadata);

/// The text of a chair profile file; throws std::runtime_error naming it when unreadable.
std::string readChairProfileText(const std::string& path);

/// The comment line that precedes the calibration block.
extern const char* const kChairCalibrationMarker;

}  // namespace wheelchair_nav
