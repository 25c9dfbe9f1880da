#include "wheelchair_nav/simulation/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelchair_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

int addVertex(TriangleMesh& mesh, const Eigen::Vector3d& p) {
  mesh.vertices.push_back(p.cast<float>());
  return static_cast<int>(mesh.vertices.size()) - 1;
}

/// Adds triangle (a, b, c), flipping its winding if needed so that it faces `outward`.
void addTriangle(TriangleMesh& mesh, int a, int b, int c, const Eigen::Vector3d& outward) {
  const Eigen::Vector3d pa = mesh.vertices[a].cast<double>();
  const Eigen::Vector3d pb = mesh.vertices[b].cast<double>();
  const Eigen::Vector3d pc = mesh.vertices[c].cast<double>();
  Eigen::Vector3d n = (pb - pa).cross(pc - pa);
  if (n.norm() <= 0.0) return;  // degenerate: invisible anyway
  if (n.dot(outward) < 0.0) {
    std::swap(b, c);
    n = -n;
  }
  mesh.triangles.emplace_back(a, b, c);
  mesh.normals.push_back(n.normalized().cast<float>());
}

void addQuad(TriangleMesh& mesh, int a, int b, int c, int d, const Eigen::Vector3d& outward) {
  addTriangle(mesh, a, b, c, outward);
  addTriangle(mesh, a, c, d, outward);
}

void addBox(TriangleMesh& mesh, const Box& box) {
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half = 0.5 * box.size;
  int corner[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const Eigen::Vector3d local((i ? 1 : -1) * half.x(), (j ? 1 : -1) * half.y(), (k ? 1 : -1) * half.z());
        corner[i][j][k] = addVertex(mesh, box.center + rotation * local);
      }
  const Eigen::Vector3d ax = rotation.col(0), ay = rotation.col(1), az = rotation.col(2);
  for (int s = 0; s < 2; ++s) {
    const double sign = s ? 1.0 : -1.0;
    addQuad(mesh, corner[s][0][0], corner[s][1][0], corner[s][1][1], corner[s][0][1], sign * ax);
    addQuad(mesh, corner[0][s][0], corner[1][s][0], corner[1][s][1], corner[0][s][1], sign * ay);
    addQuad(mesh, corner[0][0][s], corner[1][0][s], corner[1][1][s], corner[0][1][s], sign * az);
  }
}

void addCylinder(TriangleMesh& mesh, const Cylinder& cyl, int segments) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    const double x = cyl.center.x() + cyl.radius * std::cos(a);
    const double y = cyl.center.y() + cyl.radius * std::sin(a);
    addVertex(mesh, {x, y, cyl.z_min});
    addVertex(mesh, {x, y, cyl.z_max});
  }
  const int bottom_center = addVertex(mesh, {cyl.center.x(), cyl.center.y(), cyl.z_min});
  const int top_center = addVertex(mesh, {cyl.center.x(), cyl.center.y(), cyl.z_max});
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = base + 2 * i, t0 = b0 + 1, b1 = base + 2 * j, t1 = b1 + 1;
    const double mid = 2.0 * kPi * (i + 0.5) / segments;
    addQuad(mesh, b0, b1, t1, t0, {std::cos(mid), std::sin(mid), 0.0});
    addTriangle(mesh, top_center, t0, t1, Eigen::Vector3d::UnitZ());
    addTriangle(mesh, bottom_center, b0, b1, -Eigen::Vector3d::UnitZ());
  }
}

/// Half side of the floor/ceiling quad: covers every primitive with a wide margin.
double horizontalHalfExtent(const World& world) {
  double extent = 0.0;
  for (const Box& b : world.boxes)
    extent = std::max(extent, std::max(std::abs(b.center.x()), std::abs(b.center.y())) + 0.5 * b.size.norm());
  for (const Cylinder& c : world.cylinders)
    extent = std::max(extent, std::max(std::abs(c.center.x()), std::abs(c.center.y())) + c.radius);
  return std::max(kMinFloorHalfExtent, extent + 10.0);
}

void addHorizontalQuad(TriangleMesh& mesh, double z, double half, const Eigen::Vector3d& outward) {
  const int a = addVertex(mesh, {-half, -half, z});
  const int b = addVertex(mesh, {half, -half, z});
  const int c = addVertex(mesh, {half, half, z});
  const int d = addVertex(mesh, {-half, half, z});
  addQuad(mesh, a, b, c, d, outward);
}

}  // namespace

TriangleMesh triangulateWorld(const World& world, int cylinder_segments) {
  if (cylinder_segments < 3) throw std::invalid_argument("triangulateWorld: cylinder_segments must be >= 3");
  TriangleMesh mesh;
  for (const Box& box : world.boxes) addBox(mesh, box);
  for (const Cylinder& cyl : world.cylinders) addCylinder(mesh, cyl, cylinder_segments);
  const double half = horizontalHalfExtent(world);
  // The floor and ceiling are seen from inside the room: the floor faces up, the ceiling down.
  if (world.has_floor) addHorizontalQuad(mesh, world.floor_z, half, Eigen::Vector3d::UnitZ());
  if (world.hasCeiling()) addHorizontalQuad(mesh, world.ceiling_z, half, -Eigen::Vector3d::UnitZ());
  return mesh;
}

}  // namespace wheelchair_nav
