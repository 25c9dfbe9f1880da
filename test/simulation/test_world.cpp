// World YAML loading, validation, the shipped worlds and their triangulation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"

using namespace wheelchair_nav;

namespace {

const std::string kSourceDir = WHEELCHAIR_NAV_SOURCE_DIR;

/// Axis-aligned rectangle in the plane.
struct Rect {
  double x_min, x_max, y_min, y_max;
};

/// Separating-axis test of a yawed box footprint against an axis-aligned rectangle.
bool footprintIntersects(const Box& box, const Rect& r) {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const Eigen::Vector2d axes[2] = {{c, s}, {-s, c}};
  const Eigen::Vector2d half(0.5 * box.size.x(), 0.5 * box.size.y());
  const Eigen::Vector2d center = box.center.head<2>();
  // World axes: the box's extent along x and y.
  const double ex = half.x() * std::abs(c) + half.y() * std::abs(s);
  const double ey = half.x() * std::abs(s) + half.y() * std::abs(c);
  if (center.x() + ex <= r.x_min || center.x() - ex >= r.x_max) return false;
  if (center.y() + ey <= r.y_min || center.y() - ey >= r.y_max) return false;
  // Box axes: the rectangle's extent along each.
  const Eigen::Vector2d rc(0.5 * (r.x_min + r.x_max), 0.5 * (r.y_min + r.y_max));
  const Eigen::Vector2d rh(0.5 * (r.x_max - r.x_min), 0.5 * (r.y_max - r.y_min));
  for (int k = 0; k < 2; ++k) {
    const double rect_extent = rh.x() * std::abs(axes[k].x()) + rh.y() * std::abs(axes[k].y());
    if (std::abs(axes[k].dot(rc - center)) >= rect_extent + half[k]) return false;
  }
  return true;
}

bool footprintIntersects(const Cylinder& cyl, const Rect& r) {
  const double nx = std::clamp(cyl.center.x(), r.x_min, r.x_max);
  const double ny = std::clamp(cyl.center.y(), r.y_min, r.y_max);
  return std::hypot(cyl.center.x() - nx, cyl.center.y() - ny) < cyl.radius;
}

/// The ground swept by the footprints (radius 0.45 m) of a CCW square loop of `side` from (0, 0)
/// facing +x, inflated by `margin`: one rectangle per leg (it also covers the turns in place at
/// the corners, as conservative as a rectangle around each leg's stadium).
std::vector<Rect> loopFootprintRects(double side, double margin) {
  const double r = 0.45 + margin;
  return {{-r, side + r, -r, r}, {side - r, side + r, -r, side + r},
          {-r, side + r, side - r, side + r}, {-r, r, -r, side + r}};
}

/// Expects none of `shapes` (the world's boxes or cylinders, named `kind`) to reach into
/// `area`; a failure names the shape and ends with `intrusion`, what reaching in means there.
template <typename Shape>
void expectNoneIntrudes(const std::vector<Shape>& shapes, const char* kind, const Rect& area, const char* intrusion) {
  for (size_t i = 0; i < shapes.size(); ++i)
    EXPECT_FALSE(footprintIntersects(shapes[i], area))
        << kind << " " << i << " at " << shapes[i].center.transpose() << " " << intrusion;
}

}  // namespace

TEST(WorldYaml, ParsesEveryObjectType) {
  const World w = parseWorldYaml(R"(
name: test_room
floor_z: 0.1
ceiling_z: 2.9
start: {x: 1.0, y: -2.0, yaw: 0.5}
objects:
  - {type: box, center: [1, 2, 0.5], size: [0.4, 0.6, 1.0], yaw: 0.3}
  - {type: cylinder, center: [3, 4], z: [0.1, 1.2], radius: 0.25}
)");
  EXPECT_EQ(w.name, "test_room");
  EXPECT_DOUBLE_EQ(w.floor_z, 0.1);
  EXPECT_TRUE(w.has_floor);
  EXPECT_TRUE(w.hasCeiling());
  EXPECT_DOUBLE_EQ(w.ceiling_z, 2.9);
  EXPECT_TRUE(w.start_pose.isApprox(Eigen::Vector3d(1.0, -2.0, 0.5)));
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_TRUE(w.boxes[0].center.isApprox(Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_TRUE(w.boxes[0].size.isApprox(Eigen::Vector3d(0.4, 0.6, 1.0)));
  EXPECT_DOUBLE_EQ(w.boxes[0].yaw, 0.3);
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_TRUE(w.cylinders[0].center.isApprox(Eigen::Vector2d(3, 4)));
  EXPECT_DOUBLE_EQ(w.cylinders[0].z_min, 0.1);
  EXPECT_DOUBLE_EQ(w.cylinders[0].z_max, 1.2);
  EXPECT_DOUBLE_EQ(w.cylinders[0].radius, 0.25);
}

TEST(WorldYaml, DefaultsWithoutOptionalKeys) {
  const World w = parseWorldYaml("objects: []\n");
  EXPECT_EQ(w.name, "unnamed");
  EXPECT_DOUBLE_EQ(w.floor_z, 0.0);
  EXPECT_TRUE(w.has_floor);
  EXPECT_FALSE(w.hasCeiling());
  EXPECT_TRUE(w.start_pose.isZero());
  EXPECT_TRUE(w.boxes.empty());
  EXPECT_FALSE(parseWorldYaml("has_floor: false\n").has_floor);
}

TEST(WorldYaml, TableExpandsToTopAndFourLegs) {
  const World w = parseWorldYaml(
      "floor_z: 0.2\nobjects:\n  - {type: table, center: [1, 2], size: [1.0, 0.6], height: 0.75, yaw: 1.5707963267948966}\n");
  ASSERT_EQ(w.boxes.size(), 5u);
  const Box& top = w.boxes[0];
  EXPECT_NEAR(top.center.z() + 0.5 * top.size.z(), 0.2 + 0.75, 1e-12);  // upper face at floor + height
  EXPECT_NEAR(top.size.z(), 0.04, 1e-12);
  EXPECT_NEAR(top.size.x(), 1.0, 1e-12);
  for (int i = 1; i < 5; ++i) {
    const Box& leg = w.boxes[i];
    EXPECT_NEAR(leg.size.x(), 0.05, 1e-12);
    EXPECT_NEAR(leg.center.z() - 0.5 * leg.size.z(), 0.2, 1e-12);  // stands on the floor
    EXPECT_NEAR(leg.center.z() + 0.5 * leg.size.z(), 0.2 + 0.75 - 0.04, 1e-12);  // touches the top
    // Turned by 90 degrees: the long side (1.0) runs along y, so legs sit at x = 1 +- 0.275, y = 2 +- 0.475.
    EXPECT_NEAR(std::abs(leg.center.x() - 1.0), 0.275, 1e-9);
    EXPECT_NEAR(std::abs(leg.center.y() - 2.0), 0.475, 1e-9);
  }
}

TEST(WorldYaml, WallExpandsToBoxAlongSegment) {
  const World w =
      parseWorldYaml("objects:\n  - {type: wall, from: [0, 0], to: [3, 4], height: 2.5, thickness: 0.2}\n");
  ASSERT_EQ(w.boxes.size(), 1u);
  const Box& b = w.boxes[0];
  EXPECT_TRUE(b.center.isApprox(Eigen::Vector3d(1.5, 2.0, 1.25)));
  EXPECT_NEAR(b.size.x(), 5.0 + 0.2, 1e-12);  // length plus half a thickness at each end
  EXPECT_NEAR(b.size.y(), 0.2, 1e-12);
  EXPECT_NEAR(b.size.z(), 2.5, 1e-12);
  EXPECT_NEAR(b.yaw, std::atan2(4.0, 3.0), 1e-12);
}

TEST(WorldYaml, ErrorsNameTheKeyAndTheProblem) {
  struct BadWorld {
    std::string yaml;
    std::vector<std::string> message_parts;  // what its error message must say
  };
  const BadWorld bad_worlds[] = {
      {"objects:\n  - {type: sphere, center: [0, 0, 0]}\n", {"objects[0].type", "unknown type 'sphere'"}},
      {"objects:\n  - {type: box, center: [0, 0, 0], size: [1, -1, 1]}\n", {"objects[0].size", "> 0"}},
      {"objects:\n  - {type: box, center: [0, 0], size: [1, 1, 1]}\n", {"objects[0].center", "3 numbers"}},
      {"objects:\n  - {type: box, center: [0, .nan, 0], size: [1, 1, 1]}\n", {"objects[0].center", "finite"}},
      {"objects:\n  - {type: box, center: [0, 0, 0], size: [1, abc, 1]}\n", {"expected a number"}},
      {"objects:\n  - {type: box, center: [0, 0, 0]}\n  - {type: cylinder, center: [0, 0], z: [0, 1]}\n", {"objects[0].size", "missing"}},
      {"objects:\n  - {type: cylinder, center: [0, 0], z: [0, 1], radius: 0.0}\n", {"objects[0].radius"}},
      {"objects:\n  - {type: cylinder, center: [0, 0], z: [1, 0], radius: 0.2}\n", {"objects[0].z"}},
      {"objects:\n  - {type: box, center: [0, 0, 0], sise: [1, 1, 1]}\n", {"objects[0].sise", "unknown key"}},
      {"floor_z: 0\nstrat: {x: 0}\n", {"'strat'"}},
      {"objects:\n  - {type: wall, from: [1, 1], to: [1, 1], height: 2, thickness: 0.1}\n", {"objects[0].to"}},
      {"objects:\n  - {type: table, center: [0, 0], size: [1, 1], height: 0.03}\n", {"objects[0].height"}},
      {"objects: [ {type: box\n", {"syntax"}},
      {"- just a list\n", {"expected a map"}},
  };
  for (const BadWorld& bad : bad_worlds)
    EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { parseWorldYaml(bad.yaml); }, bad.message_parts)) << bad.yaml;
}

TEST(WorldYaml, FileErrorsNameTheFile) {
  const std::string missing = "/nonexistent_dir/no_such_world.yaml";
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { loadWorldYaml(missing); }, {missing}));

  const std::string path = ::testing::TempDir() + "wheelchair_nav_bad_world.yaml";
  {
    std::ofstream out(path);
    out << "name: bad\nobjects:\n  - {type: box, center: [0, 0, 0], size: [1, 1, 1]}\n"
           "  - {type: cylinder, center: [0, 0], z: [0, 1], radius: -2}\n";
  }
  // The file, the key and the line of the offending entry.
  EXPECT_TRUE(test::throwsMentioning<std::runtime_error>([&] { loadWorldYaml(path); }, {path, "objects[1].radius", ":4"}))
      << "a negative radius";
  std::remove(path.c_str());
}

TEST(ShippedWorlds, MocapLabKeepsTheSquareLoopAreaFree) {
  const World w = loadWorldYaml(kSourceDir + "/worlds/mocap_lab.yaml");
  EXPECT_EQ(w.name, "mocap_lab");
  EXPECT_TRUE(w.start_pose.isZero());
  EXPECT_GT(w.boxes.size(), 20u);
  EXPECT_GE(w.cylinders.size(), 3u);
  // x in [-0.6, 2.6], y in [-2.6, 2.6], inflated by 0.3 m.
  const Rect area{-0.9, 2.9, -2.9, 2.9};
  expectNoneIntrudes(w.boxes, "box", area, "intrudes into the loop area");
  expectNoneIntrudes(w.cylinders, "cylinder", area, "intrudes into the loop area");
}

TEST(ShippedWorlds, FootprintCheckDetectsIntrusions) {
  const Rect area{-0.9, 2.9, -2.9, 2.9};
  EXPECT_TRUE(footprintIntersects(Box{{3.0, 0.0, 0.5}, {0.4, 0.4, 1.0}, 0.0}, area));
  // Turned by 45 degrees, a corner reaches 0.283 m from the centre: clear at x = 3.3 (3.017) ...
  EXPECT_FALSE(footprintIntersects(Box{{3.3, 0.0, 0.5}, {0.4, 0.4, 1.0}, 0.785398}, area));
  // ... intruding at x = 3.15 (2.867), where the unturned box (2.95) is still clear.
  EXPECT_TRUE(footprintIntersects(Box{{3.15, 0.0, 0.5}, {0.4, 0.4, 1.0}, 0.785398}, area));
  EXPECT_FALSE(footprintIntersects(Box{{3.15, 0.0, 0.5}, {0.4, 0.4, 1.0}, 0.0}, area));
  EXPECT_TRUE(footprintIntersects(Cylinder{{3.0, 3.0}, 0.0, 1.0, 0.2}, area));
  EXPECT_FALSE(footprintIntersects(Cylinder{{3.1, 3.1}, 0.0, 1.0, 0.2}, area));
}

TEST(ShippedWorlds, RobustnessMatrixWorldsKeepTheirLoopClear) {
  // The worlds of `bench matrix` and the loop side it drives in each.
  const std::pair<std::string, double> worlds[] = {{"sparse_room", 2.0}, {"corridor_loop", 4.0}, {"cluttered_room", 2.0}};
  for (const auto& [name, side] : worlds) {
    SCOPED_TRACE(name);
    const World w = loadWorldYaml(kSourceDir + "/worlds/" + name + ".yaml");
    EXPECT_EQ(w.name, name);
    EXPECT_TRUE(w.start_pose.isZero());
    EXPECT_GE(w.boxes.size(), 4u);  // at least the walls
    for (const Rect& area : loopFootprintRects(side, 0.3)) {
      expectNoneIntrudes(w.boxes, "box", area, "is within 0.3 m of the loop's footprints");
      expectNoneIntrudes(w.cylinders, "cylinder", area, "is within 0.3 m of the loop's footprints");
    }
  }
  // The corridor is tight: its walls and block are 0.55 m from the footprints, so a 0.6 m
  // margin must find them (the check is not vacuous).
  const World corridor = loadWorldYaml(kSourceDir + "/worlds/corridor_loop.yaml");
  bool found = false;
  for (const Rect& area : loopFootprintRects(4.0, 0.6))
    for (const Box& b : corridor.boxes) found = found || footprintIntersects(b, area);
  EXPECT_TRUE(found);
}

TEST(ShippedWorlds, EmptyWallHasOnlyWalls) {
  const World w = loadWorldYaml(kSourceDir + "/worlds/empty_wall.yaml");
  EXPECT_EQ(w.boxes.size(), 4u);
  EXPECT_TRUE(w.cylinders.empty());
  for (const Box& b : w.boxes) EXPECT_NEAR(b.size.z(), 2.5, 1e-12);
}

TEST(TriangleMesh, BoxesCylindersFloorAndCeilingWithOutwardNormals) {
  World w;
  w.floor_z = 0.0;
  w.ceiling_z = 3.0;
  w.boxes.push_back(Box{{1.0, 2.0, 0.5}, {0.4, 0.6, 1.0}, 0.7});
  w.cylinders.push_back(Cylinder{{-1.0, 0.5}, 0.0, 1.5, 0.3});
  const int segments = 16;
  const TriangleMesh mesh = triangulateWorld(w, segments);
  ASSERT_EQ(mesh.triangles.size(), 12u + 4u * segments + 2u + 2u);
  ASSERT_EQ(mesh.normals.size(), mesh.triangles.size());

  auto centroid = [&](size_t t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    return ((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0f).eval();
  };
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3f& a = mesh.vertices[tri[0]];
    const Eigen::Vector3f n = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).normalized();
    EXPECT_NEAR(mesh.normals[t].norm(), 1.0f, 1e-5f);
    EXPECT_GT(n.dot(mesh.normals[t]), 0.999f) << "winding disagrees with the normal of triangle " << t;
  }
  // Box triangles: normals point away from the box centre.
  for (size_t t = 0; t < 12; ++t)
    EXPECT_GT(mesh.normals[t].dot(centroid(t) - Eigen::Vector3f(1.0f, 2.0f, 0.5f)), 0.0f);
  // Cylinder triangles: away from the axis (sides) or up/down (caps).
  for (size_t t = 12; t < 12 + 4 * segments; ++t) {
    Eigen::Vector3f from_axis = centroid(t) - Eigen::Vector3f(-1.0f, 0.5f, 0.75f);
    EXPECT_GT(mesh.normals[t].dot(from_axis), 0.0f);
  }
  // Floor up, ceiling down, both large.
  const size_t floor = 12 + 4 * segments;
  EXPECT_GT(mesh.normals[floor].z(), 0.999f);
  EXPECT_GT(mesh.normals[floor + 1].z(), 0.999f);
  EXPECT_LT(mesh.normals[floor + 2].z(), -0.999f);
  EXPECT_NEAR(centroid(floor + 2).z(), 3.0f, 1e-5f);
  float max_x = 0.0f;
  for (const auto& v : mesh.vertices) max_x = std::max(max_x, v.x());
  EXPECT_GE(max_x, static_cast<float>(kMinFloorHalfExtent));

  World no_floor;
  no_floor.has_floor = false;
  EXPECT_TRUE(triangulateWorld(no_floor).triangles.empty());
  EXPECT_THROW(triangulateWorld(w, 2), std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
