#pragma once
// Six-vectors and diagonal 6 x 6 covariances written out in one call, in the order of the
// increments (x, y, z, roll, pitch, yaw), for the gtests of the filter and its calibration.
#include "wheelchair_nav/common/increment.hpp"

namespace wheelchair_nav {
namespace test {

inline Vector6d vec6(double x, double y, double z, double roll, double pitch, double yaw) {
  Vector6d v;
  v << x, y, z, roll, pitch, yaw;
  return v;
}

inline Matrix6d diag6(double x, double y, double z, double roll, double pitch, double yaw) {
  return vec6(x, y, z, roll, pitch, yaw).asDiagonal();
}

}  // namespace test
}  // namespace wheelchair_nav
