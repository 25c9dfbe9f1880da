#pragma once
// Static world of the simulator: the floor, an optional ceiling and solid primitives.
//
// World YAML schema (all lengths in metres, angles in radians, world = mocap frame, z up):
//
//   name: mocap_lab                 # optional, default "unnamed"
//   floor_z: 0.0                    # optional, default 0.0
//   has_floor: true                 # optional, default true
//   ceiling_z: 3.0                  # optional; absent or <= floor_z: no ceiling
//   start: {x: 0.0, y: 0.0, yaw: 0.0}   # optional, the wheelchair's start pose
//   objects:                        # optional list
//     - {type: box, center: [x, y, z], size: [sx, sy, sz], yaw: 0.0}     # yaw optional
//     - {type: cylinder, center: [x, y], z: [z_min, z_max], radius: r}   # vertical axis
//     - {type: table, center: [x, y], size: [sx, sy], height: h, yaw: 0.0}
//         # stands on floor_z: a 4 cm thick top whose upper face is at floor_z + h and
//         # four 5 x 5 cm legs flush with the top's corners; yaw optional
//     - {type: wall, from: [x0, y0], to: [x1, y1], height: h, thickness: t}
//         # one box from floor_z to floor_z + h, centred on the segment, extended by t/2
//         # past both end points so that walls meeting at a corner close it
//
// Unknown keys and types are errors (they are usually typos), as are non-finite numbers,
// non-positive sizes, radii, heights and thicknesses, z_max <= z_min and zero-length walls.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace wheelchair_nav {

/// Solid box: `size` are its full extents along its own axes; it is rotated by `yaw` about
/// the world z axis through `center`.
struct Box {
  Eigen::Vector3d center{0.0, 0.0, 0.0};
  Eigen::Vector3d size{1.0, 1.0, 1.0};
  double yaw = 0.0;
};

/// Solid upright cylinder.
struct Cylinder {
  Eigen::Vector2d center{0.0, 0.0};
  double z_min = 0.0;
  double z_max = 1.0;
  double radius = 0.5;
};

struct World {
  std::string name;
  double floor_z = 0.0;
  bool has_floor = true;
  double ceiling_z = 0.0;  ///< ceiling_z <= floor_z: no ceiling
  Eigen::Vector3d start_pose{0.0, 0.0, 0.0};  ///< x, y, yaw of the wheelchair's start in the world (= mocap) frame
  // Tables and walls are expanded into boxes on loading. Every primitive is also an obstacle
  // in 2D (its footprint), whatever its z extent.
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;

  bool hasCeiling() const { return ceiling_z > floor_z; }
};

/// Reads a world file. Throws std::runtime_error naming the file and the offending key.
World loadWorldYaml(const std::string& path);

/// Same as loadWorldYaml, from YAML text (errors name the source as "<string>").
World parseWorldYaml(const std::string& yaml_text);

}  // namespace wheelchair_nav
