#include "wheelchair_nav/localization/encoder/diff_drive_kinematics.hpp"

#include <cmath>

namespace wheelchair_nav {
namespace {
// sin(a)/a and (1 - cos(a))/a, continued by their Taylor series near 0 so that the arc
// model has no 0/0 at straight motion and no loss of precision for tiny turns.
double sinOverAngle(double a) {
  if (std::abs(a) < 1e-4) return 1.0 - a * a / 6.0;
  return std::sin(a) / a;
}
double oneMinusCosOverAngle(double a) {
  if (std::abs(a) < 1e-4) return a / 2.0 - a * a * a / 24.0;
  return (1.0 - std::cos(a)) / a;
}
}  // namespace

Pose2D arcIncrement(double left_m, double right_m, double wheelbase_m) {
  // Eq. (7) with r = (wb/2)(L+R)/(L-R) and dgamma = (R-L)/wb:
  //   dX = -r sin(dgamma) = d * sin(dgamma)/dgamma, dY = r (cos(dgamma) - 1) = d * (1-cos)/dgamma
  // where d = (L+R)/2 is the arc length travelled by the base's centre.
  const BaseDisplacement disp = wheelToBase(left_m, right_m, wheelbase_m);
  const double dgamma = disp.rotation_rad;
  return Pose2D{disp.distance_m * sinOverAngle(dgamma), disp.distance_m * oneMinusCosOverAngle(dgamma),
                normalizeAngle(dgamma)};
}

}  // namespace wheelchair_nav
