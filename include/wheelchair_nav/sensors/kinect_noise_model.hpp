#pragma once
// Turns an ideal depth frame into what a Kinect v1 driver publishes (16UC1, millimetres).
#include <cstdint>
#include <vector>

#include "wheelchair_nav/sensors/depth_frame.hpp"

namespace wheelchair_nav {

struct KinectNoiseParams {
  double min_range = 0.5;  ///< [m] nearer: no return
  double max_range = 4.5;  ///< [m] farther: no return
  double axial_sigma_coeff = 1.425e-3;  ///< axial noise sigma = c * z^2 [m] (Khoshelham & Elberink 2012)
  // Depth comes from disparity d = f b / z, measured in steps of `disparity_subpixel` pixels,
  // so depth is quantised with step dz = z^2 * subpixel / (f b).
  double focal_px = 580.0;
  double baseline_m = 0.075;
  double disparity_subpixel = 0.125;
  double min_cos_incidence = 0.15;  ///< |n . ray_dir| below this (grazing): no return
  // Shadow / edge holes: a pixel is missing when one of its 4 neighbours (in the ideal image,
  // a neighbour with no hit counting as depth 0) differs in depth by more than
  // max(edge_jump_m, edge_jump_relative * z_near), z_near the nearer of the two depths.
  // The relative part keeps slanted surfaces far away, whose neighbours legitimately differ
  // by several centimetres, intact.
  double edge_jump_m = 0.10;
  double edge_jump_relative = 0.05;
  double random_dropout = 0.002;  ///< probability that a surviving pixel is missing anyway
};

/// Per pixel, in this order: range gate, grazing gate, edge holes, random dropout, axial
/// Gaussian noise in depth, disparity quantisation (d = f b / z rounded to the subpixel step,
/// back to z), rounding to millimetres. Deterministic for a given seed and call sequence.
/// Not thread-safe (it owns the random state); use one model per camera.
class KinectNoiseModel {
 public:
  /// Throws std::invalid_argument for inconsistent parameters (e.g. min_range >= max_range).
  KinectNoiseModel(KinectNoiseParams params, uint64_t seed);

  /// Writes a 16UC1 image in millimetres (0 = no return), as the openni/freenect driver does.
  /// depth_mm is resized to ideal.width * ideal.height (no allocation once it has that size).
  /// Throws std::invalid_argument when ideal's buffers do not match its width and height.
  void apply(const DepthFrame& ideal, std::vector<uint16_t>& depth_mm);

  const KinectNoiseParams& params() const { return params_; }
  double axialSigma(double z) const { return params_.axial_sigma_coeff * z * z; }
  /// Depth step between neighbouring disparity levels at depth z [m].
  double quantisationStep(double z) const {
    return z * z * params_.disparity_subpixel / (params_.focal_px * params_.baseline_m);
  }

 private:
  KinectNoiseParams params_;
  uint64_t rng_state_;
  std::vector<float> standard_normal_;  ///< equiprobable quantiles of N(0, 1), unit variance
  std::vector<uint16_t> millimetres_of_level_;  ///< output depth of each disparity level
};

}  // namespace wheelchair_nav
