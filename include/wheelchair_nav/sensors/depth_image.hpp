#pragma once
// A depth image in the encoding it came in (REP-118): 16-bit integers with a scale (drivers'
// millimetres, the TUM RGB-D benchmark's 5000 per metre) or float metres (32FC1). Kept as it
// came: 32FC1 is not rounded to units, and 16-bit recordings, which the offline tools hold
// whole, take half the memory of floats. depth_decoding.hpp reads either.
#include <cstdint>
#include <vector>

namespace wheelchair_nav {

/// Row-major width x height pixels in exactly one of two vectors:
/// - `values` (16UC1, mono16, a TUM PNG): depth [m] = value / units_per_metre, 0 = no return;
/// - `metres` (32FC1): depth [m], NaN (or anything not finite and positive) = no return.
struct DepthImage {
  int width = 0;
  int height = 0;
  double units_per_metre = 1000.0;  ///< of `values`
  std::vector<uint16_t> values;
  std::vector<float> metres;
};

}  // namespace wheelchair_nav
