# Sparse room: a 7 x 9 m living/therapy room with plain walls and few pieces of furniture,
# walls 2.5 m high (issue 12's robustness matrix, `./wheelchair bench matrix`).
#
# Frame: world = mocap frame, z up, metres and radians. Wall centre lines at x = -2.55, 4.55
# and y = -3.05, 6.05 (inner faces at x = -2.5, 4.5 and y = -3.0, 6.0). The wheelchair starts
# at (0, 0) facing +x and drives 2 x 2 m squares counter-clockwise (0,0)->(2,0)->(2,2)->(0,2);
# every footprint (radius 0.45 m) along that loop is at least 0.3 m from any object (test_world
# checks it); the furniture keeps out of x, y in [-1.0, 3.0] to leave room for drift.
#
# Not furnished to help ICP: the Kinect (1.1 m up, pitched 0.2 rad down, 0.5-4.5 m) sees
# - leg 1, facing +x: the floor and the plain east wall, 2.5-4.5 m ahead, nothing else
#   (the east wall, inner face x = 4.5, is bare over its whole 9 m);
# - leg 2, facing +y: only the floor at first (the north wall is 4-6 m away), the wall and a
#   door at the end;
# - legs 3 and 4, facing -x and -y: the west wall with a sofa and a bookcase, the south wall
#   with a radiator and a plant in the corner.
#
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: sparse_room
floor_z: 0.0
ceiling_z: 2.7
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  # ---- walls ----
  - {type: wall, from: [-2.55, -3.05], to: [4.55, -3.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [4.55, -3.05], to: [4.55, 6.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [4.55, 6.05], to: [-2.55, 6.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-2.55, 6.05], to: [-2.55, -3.05], height: 2.5, thickness: 0.1}

  # ---- west wall: a sofa, a bookcase, a low table in front of the sofa ----
  - {type: box, center: [-2.05, 2.5, 0.22], size: [0.9, 2.0, 0.44]}      # seat
  - {type: box, center: [-2.4, 2.5, 0.6], size: [0.2, 2.0, 0.8]}         # backrest
  - {type: box, center: [-2.05, 1.43, 0.32], size: [0.9, 0.15, 0.64]}    # arm
  - {type: box, center: [-2.05, 3.57, 0.32], size: [0.9, 0.15, 0.64]}    # arm
  - {type: table, center: [-1.3, 4.4], size: [1.0, 0.6], height: 0.45}
  - {type: box, center: [-2.3, 5.0, 0.95], size: [0.35, 1.0, 1.9]}       # closed bookcase

  # ---- south wall: a radiator under the window, a plant in the corner ----
  - {type: box, center: [1.0, -2.93, 0.45], size: [1.2, 0.1, 0.6]}
  - {type: cylinder, center: [-2.1, -2.6], z: [0.0, 0.4], radius: 0.2}   # pot
  - {type: cylinder, center: [-2.1, -2.6], z: [0.4, 1.3], radius: 0.3}   # foliage

  # ---- north wall: a door, slightly proud of the wall ----
  - {type: box, center: [3.2, 5.98, 1.02], size: [0.9, 0.04, 2.04]}
