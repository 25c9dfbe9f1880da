# Corridor loop: a 2 m wide corridor running around a 2 x 2 m central block (a ring), walls and
# ceiling 2.5 m high, two door recesses and little furniture (issue 12's robustness matrix,
# `./wheelchair bench matrix`, which drives it with side 4).
#
# Frame: world = mocap frame, z up, metres and radians. Outer wall inner faces at x = -1, 5 and
# y = -1, 5 (centre lines 5 cm further out); the central block fills x, y in [1, 3]. The
# corridor's centre line is the square (0,0)->(4,0)->(4,4)->(0,4): the wheelchair starts at
# (0, 0) facing +x and drives 4 x 4 m squares counter-clockwise (launch arg side:=4). Every
# footprint (radius 0.45 m) along that loop is 0.55 m from the walls, so 0.25 m more than the
# 0.3 m margin (test_world checks it), and the furniture stands in those 0.25 m.
# Note: with encoder-only control the true path drifts outwards (the chair under-rotates);
# after one loop it is off by more than the 0.25 m of slack. The simulator has no collisions.
#
# Not furnished to help ICP: along each leg the Kinect sees the floor, two long parallel walls
# and, only for the last metres, the end wall 5 m away at the start; the recesses, a pilaster,
# a radiator and a notice board are the only features along the way.
#
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: corridor_loop
floor_z: 0.0
ceiling_z: 2.5
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  # ---- outer walls; the south one has a door recess at x in [1.5, 2.5], the east one at
  #      y in [2.3, 3.3], both 0.4 m deep with a door at the back ----
  - {type: wall, from: [-1.05, -1.05], to: [1.45, -1.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [2.55, -1.05], to: [5.05, -1.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [1.45, -1.05], to: [1.45, -1.45], height: 2.5, thickness: 0.1}
  - {type: wall, from: [2.55, -1.05], to: [2.55, -1.45], height: 2.5, thickness: 0.1}
  - {type: wall, from: [1.45, -1.45], to: [2.55, -1.45], height: 2.5, thickness: 0.1}
  - {type: box, center: [2.0, -1.38, 1.02], size: [0.9, 0.04, 2.04]}      # door
  - {type: wall, from: [5.05, -1.05], to: [5.05, 2.25], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.05, 3.35], to: [5.05, 5.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.05, 2.25], to: [5.45, 2.25], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.05, 3.35], to: [5.45, 3.35], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.45, 2.25], to: [5.45, 3.35], height: 2.5, thickness: 0.1}
  - {type: box, center: [5.38, 2.8, 1.02], size: [0.04, 0.9, 2.04]}       # door
  - {type: wall, from: [5.05, 5.05], to: [-1.05, 5.05], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-1.05, 5.05], to: [-1.05, -1.05], height: 2.5, thickness: 0.1}

  # ---- the central block ----
  - {type: box, center: [2.0, 2.0, 1.25], size: [2.0, 2.0, 2.5]}

  # ---- little furniture, all within 0.25 m of a wall ----
  - {type: box, center: [4.92, 0.0, 1.25], size: [0.16, 0.3, 2.5]}        # pilaster, east wall
  - {type: box, center: [-0.93, 2.0, 0.45], size: [0.1, 1.0, 0.6]}        # radiator, west wall
  - {type: box, center: [2.0, 3.015, 1.4], size: [1.2, 0.03, 0.9]}        # notice board on the block
  - {type: cylinder, center: [2.5, 0.9], z: [0.6, 1.1], radius: 0.08}     # fire extinguisher on the block
  - {type: box, center: [2.0, 4.97, 0.9], size: [4.0, 0.05, 0.05]}        # handrail, north wall
  - {type: cylinder, center: [-0.86, 4.86], z: [0.0, 0.6], radius: 0.12}  # bin in the corner
