#pragma once
// Differential-drive arc model of the paper (Mashali et al., eq. 1 and its local form, eq. 7).
#include "wheelchair_nav/common/pose2d.hpp"

namespace wheelchair_nav {

/// Local motion of the base frame for one encoder interval (eq. 7): the chair moves on a
/// circular arc whose chord and heading change follow from the wheel travels.
/// left_m / right_m: distance travelled by each wheel [m]; wheelbase_m: distance between them.
/// Exact in the straight-line limit (R == L), where the arc radius is infinite.
Pose2D arcIncrement(double left_m, double right_m, double wheelbase_m);

/// Eq. (1): the pose after applying one interval's arc to `pose`.
inline Pose2D integrateArc(const Pose2D& pose, double left_m, double right_m, double wheelbase_m) {
  return pose * arcIncrement(left_m, right_m, wheelbase_m);
}

/// Linear and angular displacement of the base for given wheel travels.
struct BaseDisplacement {
  double distance_m;
  double rotation_rad;
};
inline BaseDisplacement wheelToBase(double left_m, double right_m, double wheelbase_m) {
  return {0.5 * (left_m + right_m), (right_m - left_m) / wheelbase_m};
}

}  // namespace wheelchair_nav
