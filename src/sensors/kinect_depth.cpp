#include "wheelchair_nav/sensors/kinect_depth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wheelchair_nav {

CameraIntrinsics kinectV1DepthIntrinsics() {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 575.8157;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

double KinectDisparityModel::metres(uint16_t raw) const {
  if (raw >= kKinectRawNoValue) return 0.0;
  const double inverse_depth = inverse_depth_scale * raw + inverse_depth_offset;
  return inverse_depth > 0.0 ? 1.0 / inverse_depth : 0.0;
}

uint16_t KinectDisparityModel::raw(double metres) const {
  if (!(metres > 0.0) || !std::isfinite(metres)) return kKinectRawNoValue;
  const double value = std::round((1.0 / metres - inverse_depth_offset) / inverse_depth_scale);
  if (!(value >= 0.0) || value >= kKinectRawNoValue) return kKinectRawNoValue;
  return static_cast<uint16_t>(value);
}

std::string KinectDisparityModel::validate() const {
  if (!std::isfinite(inverse_depth_scale) || !(inverse_depth_scale < 0.0))
    return "inverse_depth_scale: must be finite and < 0 (depth grows with raw disparity)";
  if (!std::isfinite(inverse_depth_offset) || !(inverse_depth_offset > 0.0))
    return "inverse_depth_offset: must be finite and > 0 (raw 0 is the nearest depth)";
  return "";
}

KinectDepthFormat parseKinectDepthFormat(const std::string& name) {
  if (name == "11bit") return KinectDepthFormat::kRaw11Bit;
  if (name == "mm") return KinectDepthFormat::kMillimetres;
  throw std::invalid_argument("must be '11bit' (raw disparity, converted here) or 'mm' (the device's millimetres), got '" +
                              name + "'");
}

DepthImageEncoding parseDepthImageEncoding(const std::string& name) {
  if (name == "16UC1") return DepthImageEncoding::kMillimetres16UC1;
  if (name == "32FC1") return DepthImageEncoding::kMetres32FC1;
  throw std::invalid_argument("must be '16UC1' (millimetres) or '32FC1' (metres), got '" + name + "'");
}

KinectDepthConverter::KinectDepthConverter(const KinectDisparityModel& model) : model_(model) {
  const std::string why = model.validate();
  if (!why.empty()) throw std::invalid_argument("Kinect disparity model: " + why);
  for (size_t raw = 0; raw < millimetres_of_raw_.size(); ++raw) {
    const double mm = std::round(1000.0 * model_.metres(static_cast<uint16_t>(raw)));
    // Beyond 16 bits is beyond any Kinect's range: no return rather than a wrapped value.
    millimetres_of_raw_[raw] = mm > 0.0 && mm <= 65535.0 ? static_cast<uint16_t>(mm) : 0;
  }
}

void KinectDepthConverter::toMillimetres(KinectDepthFormat format, const uint16_t* in, size_t count,
                                         std::vector<uint16_t>& out) const {
  out.resize(count);
  if (format == KinectDepthFormat::kMillimetres) {
    std::copy(in, in + count, out.begin());
    return;
  }
  // Only the low 11 bits carry disparity; anything above is no data.
  for (size_t i = 0; i < count; ++i) out[i] = in[i] < millimetres_of_raw_.size() ? millimetres_of_raw_[in[i]] : 0;
}

void KinectDepthConverter::toMetres(KinectDepthFormat format, const uint16_t* in, size_t count,
                                    std::vector<float>& out) const {
  out.resize(count);
  constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < count; ++i) {
    uint16_t mm = in[i];
    if (format == KinectDepthFormat::kRaw11Bit) mm = in[i] < millimetres_of_raw_.size() ? millimetres_of_raw_[in[i]] : 0;
    out[i] = mm == 0 ? kNoReturn : 0.001f * static_cast<float>(mm);
  }
}

}  // namespace wheelchair_nav
