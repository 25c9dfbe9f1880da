#include "wheelchair_nav/simulation/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {
namespace {

constexpr double kNearPlane = 0.05;  // [m] along optical z
// Spans are widened by this many pixels so that a pixel centre exactly on an edge shared by
// two triangles is drawn by at least one of them despite rounding (the z-test sorts it out).
constexpr double kEdgeSlackPx = 1e-6;

}  // namespace

DepthRenderer::DepthRenderer(TriangleMesh mesh, CameraIntrinsics intrinsics, double max_render_range)
    : intrinsics_(intrinsics), max_render_range_(max_render_range) {
  if (intrinsics.width <= 0 || intrinsics.height <= 0)
    throw std::invalid_argument("DepthRenderer: image width and height must be > 0");
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0))
    throw std::invalid_argument("DepthRenderer: focal lengths must be > 0");
  if (!(max_render_range > kNearPlane)) throw std::invalid_argument("DepthRenderer: max_render_range must be > 0.05 m");
  if (mesh.normals.size() != mesh.triangles.size())
    throw std::invalid_argument("DepthRenderer: the mesh needs one normal per triangle");

  const int vertex_count = static_cast<int>(mesh.vertices.size());
  facets_.reserve(mesh.triangles.size());
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Eigen::Vector3i& tri = mesh.triangles[i];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= vertex_count) throw std::invalid_argument("DepthRenderer: vertex index out of range");
    Facet f;
    f.a = mesh.vertices[tri[0]].cast<double>();
    f.b = mesh.vertices[tri[1]].cast<double>();
    f.c = mesh.vertices[tri[2]].cast<double>();
    f.normal = mesh.normals[i].cast<double>().normalized();
    f.offset = f.normal.dot(f.a);
    facets_.push_back(f);
  }

  inverse_ray_norm_.resize(static_cast<size_t>(intrinsics.width) * intrinsics.height);
  for (int v = 0; v < intrinsics.height; ++v) {
    const double y = (v - intrinsics.cy) / intrinsics.fy;
    for (int u = 0; u < intrinsics.width; ++u) {
      const double x = (u - intrinsics.cx) / intrinsics.fx;
      inverse_ray_norm_[static_cast<size_t>(v) * intrinsics.width + u] =
          static_cast<float>(1.0 / std::sqrt(x * x + y * y + 1.0));
    }
  }
}

void DepthRenderer::render(const Eigen::Isometry3d& T_world_optical, DepthFrame& frame) const {
  const int width = intrinsics_.width, height = intrinsics_.height;
  const size_t pixels = static_cast<size_t>(width) * height;
  frame.width = width;
  frame.height = height;
  frame.depth.resize(pixels);
  frame.cos_incidence.resize(pixels);

  // While rasterising, depth holds 1/z (affine in the image for a plane, so bigger = nearer)
  // and cos_incidence the winner's plane distance from the camera; both are resolved below.
  const float far_inverse_depth = static_cast<float>(1.0 / max_render_range_);
  std::fill(frame.depth.begin(), frame.depth.end(), far_inverse_depth);
  std::fill(frame.cos_incidence.begin(), frame.cos_incidence.end(), 0.0f);

  const Eigen::Isometry3d T_optical_world = T_world_optical.inverse();
  const Eigen::Matrix3d R = T_optical_world.linear();
  const Eigen::Vector3d t = T_optical_world.translation();
  const Eigen::Vector3d camera = T_world_optical.translation();
  for (const Facet& facet : facets_) rasterize(facet, R, t, camera, frame);

  // cos(incidence) = |n . ray| / |ray| and n . ray = -distance / z for points of the plane.
  float* depth = frame.depth.data();
  float* cosine = frame.cos_incidence.data();
  const float* inverse_norm = inverse_ray_norm_.data();
  for (size_t i = 0; i < pixels; ++i) {
    const float inverse_depth = depth[i];
    const bool hit = inverse_depth > far_inverse_depth;
    depth[i] = hit ? 1.0f / inverse_depth : 0.0f;
    cosine[i] = std::min(cosine[i] * inverse_depth * inverse_norm[i], 1.0f);
  }
}

void DepthRenderer::rasterize(const Facet& facet, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                              const Eigen::Vector3d& camera_in_world, DepthFrame& frame) const {
  // One-sided surfaces: the camera must be strictly in front of the plane.
  const double distance = facet.normal.dot(camera_in_world) - facet.offset;
  if (distance <= 1e-9) return;

  const Eigen::Vector3d corners[3] = {R * facet.a + t, R * facet.b + t, R * facet.c + t};
  const double z_min = std::min({corners[0].z(), corners[1].z(), corners[2].z()});
  const double z_max = std::max({corners[0].z(), corners[1].z(), corners[2].z()});
  if (z_max <= kNearPlane || z_min >= max_render_range_) return;

  // Clip against the near plane (Sutherland-Hodgman, one plane: at most 4 vertices).
  Eigen::Vector3d polygon[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& p = corners[i];
    const Eigen::Vector3d& q = corners[(i + 1) % 3];
    const bool p_in = p.z() >= kNearPlane, q_in = q.z() >= kNearPlane;
    if (p_in) polygon[count++] = p;
    if (p_in != q_in) polygon[count++] = p + (kNearPlane - p.z()) / (q.z() - p.z()) * (q - p);
  }

  const CameraIntrinsics& k = intrinsics_;
  double sx[4], sy[4];
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (int i = 0; i < count; ++i) {
    sx[i] = k.fx * polygon[i].x() / polygon[i].z() + k.cx;
    sy[i] = k.fy * polygon[i].y() / polygon[i].z() + k.cy;
    x_lo = std::min(x_lo, sx[i]);
    x_hi = std::max(x_hi, sx[i]);
    y_lo = std::min(y_lo, sy[i]);
    y_hi = std::max(y_hi, sy[i]);
  }
  if (x_hi < -kEdgeSlackPx || x_lo > k.width - 1 + kEdgeSlackPx) return;
  const int v_begin = static_cast<int>(std::ceil(std::max(y_lo - kEdgeSlackPx, 0.0)));
  const int v_end = static_cast<int>(std::floor(std::min(y_hi + kEdgeSlackPx, k.height - 1.0)));
  if (v_begin > v_end) return;

  double area2 = 0.0;
  for (int i = 0; i < count; ++i) {
    const int j = (i + 1) % count;
    area2 += sx[i] * sy[j] - sx[j] * sy[i];
  }
  if (std::abs(area2) < 1e-12) return;
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;

  // Inside edge i: orientation * ((x_j - x_i)(v - y_i) - (y_j - y_i)(u - x_i)) >= 0.
  // Per row this bounds u from one side: u >= bound (left edges) or u <= bound (right edges),
  // with bound(v) = offset + slope * v. Horizontal edges are already the row range's limits.
  struct EdgeBound {
    double offset, slope;
    bool is_left;
  };
  EdgeBound bounds[4];
  int bound_count = 0;
  for (int i = 0; i < count; ++i) {
    const int j = (i + 1) % count;
    const double ex = sx[j] - sx[i], ey = sy[j] - sy[i];
    if (ey == 0.0) continue;
    // Solve for u where the edge function is 0: u = x_i + ex (v - y_i) / ey.
    const double slope = ex / ey;
    bounds[bound_count++] = EdgeBound{sx[i] - slope * sy[i], slope, orientation * ey < 0.0};
  }

  // 1/z = A u + B v + C on the plane n_c . X = -distance, with X = z ((u - cx)/fx, (v - cy)/fy, 1).
  const Eigen::Vector3d n = R * facet.normal;
  const float A = static_cast<float>(-n.x() / (k.fx * distance));
  const double B = -n.y() / (k.fy * distance);
  const double C = -(n.z() - n.x() * k.cx / k.fx - n.y() * k.cy / k.fy) / distance;
  const float distance_f = static_cast<float>(distance);

  float* inverse_depth = frame.depth.data();
  float* plane_distance = frame.cos_incidence.data();
  for (int v = v_begin; v <= v_end; ++v) {
    double u_lo = 0.0, u_hi = k.width - 1.0;
    for (int e = 0; e < bound_count; ++e) {
      const double bound = bounds[e].offset + bounds[e].slope * v;
      if (bounds[e].is_left)
        u_lo = std::max(u_lo, bound - kEdgeSlackPx);
      else
        u_hi = std::min(u_hi, bound + kEdgeSlackPx);
    }
    if (u_lo > u_hi) continue;
    const int u_begin = static_cast<int>(std::ceil(u_lo));
    const int u_end = static_cast<int>(std::floor(u_hi));
    const size_t row = static_cast<size_t>(v) * k.width;
    float* zrow = inverse_depth + row;
    float* drow = plane_distance + row;
    const float row_base = static_cast<float>(B * v + C);
    for (int u = u_begin; u <= u_end; ++u) {
      const float iz = row_base + A * static_cast<float>(u);
      if (iz > zrow[u]) {
        zrow[u] = iz;
        drow[u] = distance_f;
      }
    }
  }
}

}  // namespace wheelchair_nav
