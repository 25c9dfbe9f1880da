#pragma once
// A 16-bit depth image as drivers and datasets store it.
#include <cstdint>
#include <vector>

namespace wheelchair_nav {

/// Row-major width x height values; depth [m] = value / units_per_metre, 0 = no return.
/// (Kinect drivers publish millimetres, 1000; the TUM RGB-D benchmark stores 5000.)
struct DepthImage {
  int width = 0;
  int height = 0;
  double units_per_metre = 1000.0;
  std::vector<uint16_t> values;
};

}  // namespace wheelchair_nav
