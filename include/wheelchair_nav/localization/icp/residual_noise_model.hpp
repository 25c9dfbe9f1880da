#pragma once
// How much a point-to-plane residual of a Kinect point at depth z is to be trusted.

namespace wheelchair_nav {

/// sigma(z) = floor_m + per_m2 * z^2 (Kinect v1 depth noise and disparity quantisation both
/// grow as z^2). A residual r weighs huber(r / sigma) / sigma^2: least squares in units of
/// the expected noise, with a Huber kernel only beyond huber_sigmas. The kernel must stay
/// wide: quantised depth gives skewed residuals, the same skew all over a surface seen at
/// one depth, and a narrow kernel turns that skew into a motion bias.
struct ResidualNoiseModel {
  double floor_m = 0.002;
  double per_m2 = 0.0025;
  double huber_sigmas = 3.0;

  double sigma(double z) const { return floor_m + per_m2 * z * z; }

  double weight(double residual, double z) const {
    const double s = sigma(z);
    const double normalised = (residual < 0.0 ? -residual : residual) / s;
    const double huber = normalised <= huber_sigmas ? 1.0 : huber_sigmas / normalised;
    return huber / (s * s);
  }
};

}  // namespace wheelchair_nav
