#pragma once
// A registration that passes every quality gate of the EKF, for the filter's gtests.
#include "wheelchair_nav/localization/fusion/increment_ekf.hpp"

namespace wheelchair_nav {
namespace test {

inline IcpMeasurement goodRegistration(const Vector6d& increment) {
  IcpMeasurement icp;
  icp.increment = increment;
  icp.converged = true;
  icp.inlier_ratio = 0.9;
  icp.fitness = 1e-4;
  return icp;
}

}  // namespace test
}  // namespace wheelchair_nav
