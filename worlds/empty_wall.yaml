# Degenerate-geometry world: a bare 12 x 8 m room, walls 2.5 m high, nothing else.
#
# Frame: world = mocap frame, z up, metres and radians. Wall centre lines at x = -8.5 and
# x = 3.5, y = -4 and y = 4 (inner faces 5 cm inside). The wheelchair starts at (0, 0)
# facing +x, so the 2 x 2 m square loops (x in [0, 2], |y| <= 2) still fit. At (2, 0),
# heading 0, a camera 1 m above the floor sees nothing but the flat wall x = 3.45 1.45 m
# ahead filling its whole image: point-to-plane ICP cannot resolve translation along y
# or z there, nor rotation about the wall normal (for the chair: sliding sideways).
#
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: empty_wall
floor_z: 0.0
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  - {type: wall, from: [-8.5, -4.0], to: [3.5, -4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [3.5, -4.0], to: [3.5, 4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [3.5, 4.0], to: [-8.5, 4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-8.5, 4.0], to: [-8.5, -4.0], height: 2.5, thickness: 0.1}
