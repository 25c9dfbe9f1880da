#pragma once
// A Kinect v1's depth buffers as libfreenect delivers them, into REP-118 depth images: the
// raw 11-bit disparity (FREENECT_DEPTH_11BIT, what fakenect replays) through a disparity
// model, or the device's own millimetres (FREENECT_DEPTH_MM), into 16UC1 millimetres or 32FC1
// metres. Also the factory intrinsics of the depth (IR) camera.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"

namespace wheelchair_nav {

/// libfreenect's "no data" value of an 11-bit raw pixel (FREENECT_DEPTH_RAW_NO_VALUE).
constexpr uint16_t kKinectRawNoValue = 2047;

/// The Kinect v1 depth camera at 640 x 480 as the factory sets it (no calibration): the IR
/// camera's nominal focal length, 575.8 px (what the OpenNI driver reports for VGA depth),
/// principal point at the image centre. Not the colour camera's 525 px: the driver publishes
/// unregistered depth, in the IR camera's geometry.
CameraIntrinsics kinectV1DepthIntrinsics();

/// Raw disparity to depth: 1 / z [1/m] = inverse_depth_scale * raw + inverse_depth_offset, a
/// fit over many Kinect v1 units (N. Burrus); one step of raw is 1/8 pixel of disparity.
struct KinectDisparityModel {
  double inverse_depth_scale = -0.0030711016;  ///< 1/m per raw step (negative: far = large raw)
  double inverse_depth_offset = 3.3309495161;  ///< 1/m at raw 0

  /// Depth [m] of a raw value; 0 for "no data" (>= kKinectRawNoValue) or a raw value beyond
  /// the model's infinity.
  double metres(uint16_t raw) const;
  /// The raw value nearest to depth z [m]; kKinectRawNoValue for z <= 0, non-finite or out of
  /// the 11-bit range (too near or too far).
  uint16_t raw(double metres) const;
  /// Empty when usable, else which coefficient is wrong and why.
  std::string validate() const;
};

/// What libfreenect is asked for, and so what the buffer holds.
enum class KinectDepthFormat { kRaw11Bit, kMillimetres };
/// What the driver publishes (REP-118).
enum class DepthImageEncoding { kMillimetres16UC1, kMetres32FC1 };

/// "11bit" | "mm" -> format; throws std::invalid_argument naming the accepted values.
KinectDepthFormat parseKinectDepthFormat(const std::string& name);
/// "16UC1" | "32FC1" -> encoding; throws std::invalid_argument naming the accepted values.
DepthImageEncoding parseDepthImageEncoding(const std::string& name);

/// Converts whole frames by a 2048-entry table built once from the model.
class KinectDepthConverter {
 public:
  /// Throws std::invalid_argument when the model does not validate.
  explicit KinectDepthConverter(const KinectDisparityModel& model = KinectDisparityModel());

  /// `count` pixels of `format` into 16UC1 millimetres (0 = no return); out is resized.
  void toMillimetres(KinectDepthFormat format, const uint16_t* in, size_t count, std::vector<uint16_t>& out) const;
  /// `count` pixels of `format` into 32FC1 metres (NaN = no return, as REP-118 says); out is resized.
  void toMetres(KinectDepthFormat format, const uint16_t* in, size_t count, std::vector<float>& out) const;

  const KinectDisparityModel& model() const { return model_; }

 private:
  KinectDisparityModel model_;
  std::array<uint16_t, 2048> millimetres_of_raw_{};  ///< 0 = no return
};

}  // namespace wheelchair_nav
