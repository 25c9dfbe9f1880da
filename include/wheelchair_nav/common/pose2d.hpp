#pragma once

#include <cmath>

namespace wheelchair_nav {

/// Wraps an angle [rad] into (-pi, pi]. NaN stays NaN.
inline double normalizeAngle(double angle) {
  constexpr double kPi = 3.14159265358979323846;
  // std::remainder is exact and returns [-pi, pi]; fold -pi onto +pi for a half-open range.
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

/// Planar rigid transform / pose: position [m] and heading [rad].
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  /// a * b: first a, then b expressed in a's frame (b mapped into a's parent frame).
  Pose2D operator*(const Pose2D& b) const {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    return Pose2D{x + c * b.x - s * b.y, y + s * b.x + c * b.y, normalizeAngle(yaw + b.yaw)};
  }

  /// The pose p such that (*this) * p == identity.
  Pose2D inverse() const {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    return Pose2D{-c * x - s * y, s * x - c * y, normalizeAngle(-yaw)};
  }
};

/// A pose with its time stamp [s].
struct StampedPose2D {
  double t = 0.0;
  Pose2D pose;
};

}  // namespace wheelchair_nav
