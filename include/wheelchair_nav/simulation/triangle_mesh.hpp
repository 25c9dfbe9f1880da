#pragma once
// The world as one triangle soup, built once so that depth rendering can rasterise it.
#include <Eigen/Core>
#include <vector>

#include "wheelchair_nav/simulation/world.hpp"

namespace wheelchair_nav {

/// Closed surfaces of the world. Triangles are wound counter-clockwise seen from outside,
/// so (b - a) x (c - a) points along the stored outward normal.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices
  std::vector<Eigen::Vector3f> normals;    ///< per triangle, unit, outward (floor: up, ceiling: down)
};

/// Half side length [m] of the floor and ceiling quads: at least this, centred on the origin,
/// and always 10 m beyond the farthest primitive.
constexpr double kMinFloorHalfExtent = 20.0;

/// Triangulates every box (12 triangles), every cylinder (a prism of `cylinder_segments`
/// sides with vertices on the true circle, plus its caps), the floor and the ceiling.
/// Throws std::invalid_argument when cylinder_segments < 3.
TriangleMesh triangulateWorld(const World& world, int cylinder_segments = 24);

}  // namespace wheelchair_nav
