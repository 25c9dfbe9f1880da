#pragma once
// Ideal (noise-free) depth images of a triangle mesh, by z-buffer rasterisation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"
#include "wheelchair_nav/sensors/depth_frame.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"

namespace wheelchair_nav {

/// Renders depth as a camera at a given pose sees the mesh.
///
/// Pixel convention: pixel (u, v) (column u, row v, from 0) samples the ray
/// ((u - cx) / fx, (v - cy) / fy, 1) of the optical frame, i.e. exactly what
/// depth_image_proc's point_cloud_xyz inverts, so reprojected points lie on the surfaces.
///
/// Surfaces are one-sided: a triangle is drawn only when the camera is on the side its
/// outward normal points to (closed solids look the same; the inside of a solid is empty).
/// Depth is clipped at a 5 cm near plane and at max_render_range (along optical z).
/// render() is const and keeps no scratch state, so one renderer may serve several threads.
class DepthRenderer {
 public:
  /// Throws std::invalid_argument for non-positive image size, focal lengths or range.
  DepthRenderer(TriangleMesh mesh, CameraIntrinsics intrinsics, double max_render_range = 10.0);

  /// T_world_optical: pose of the camera optical frame (z forward, x right, y down;
  /// REP-103 optical) in the world frame. Reuses frame's buffers: no allocation once the
  /// frame has the right size.
  void render(const Eigen::Isometry3d& T_world_optical, DepthFrame& frame) const;

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  double maxRenderRange() const { return max_render_range_; }

 private:
  /// A mesh triangle with what per-frame setup needs, in the world frame.
  struct Facet {
    Eigen::Vector3d a, b, c;
    Eigen::Vector3d normal;  ///< unit, outward
    double offset;           ///< normal . a: the plane is normal . x = offset
  };

  void rasterize(const Facet& facet, const Eigen::Matrix3d& R_optical_world, const Eigen::Vector3d& t_optical_world,
                 const Eigen::Vector3d& camera_in_world, DepthFrame& frame) const;

  std::vector<Facet> facets_;
  CameraIntrinsics intrinsics_;
  double max_render_range_;
  std::vector<float> inverse_ray_norm_;  ///< 1 / |((u - cx)/fx, (v - cy)/fy, 1)| per pixel
};

}  // namespace wheelchair_nav
