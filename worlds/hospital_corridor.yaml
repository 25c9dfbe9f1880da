# A long hospital corridor (issue 13: a map that grows): 2.4 m between the walls' faces, 26 m
# long, four door alcoves, handrails, and things parked along the walls, two of them far
# enough out that the chair must weave (test/corridor_drive.test drives it 18 m through the
# move_base action; the obstacle map grows from its 12 x 12 m start extent to cover the drive).
#
# Frame: world = mocap frame, z up, metres. The wall faces are at y = -1.2 and 1.2 (centre
# lines 5 cm further out), the end walls' at x = -1.5 and 24.5. The chair starts at (0, 0)
# facing +x, down the corridor's centre line.
# Through the 0.55 m inflation (footprint 0.45 m + 0.10 m) the centre keeps a free lane
# everywhere: y in [-0.65, 0.65] between the walls, [-0.65, -0.2] past the parked wheelchair
# at x = 9.5 and [0.2, 0.65] past the linen cart at x = 14.5; the rest stands within 0.5 m of
# a wall. Ceiling lights aside (above the 1.5 m band), the corridor is bare: few features for
# ICP, which this world is not for.
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: hospital_corridor
floor_z: 0.0
ceiling_z: 2.6
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  # ---- end walls ----
  - {type: wall, from: [-1.55, -1.25], to: [-1.55, 1.25], height: 2.6, thickness: 0.1}
  - {type: wall, from: [24.55, -1.25], to: [24.55, 1.25], height: 2.6, thickness: 0.1}

  # ---- south wall (y = -1.25), door alcoves 1.2 m wide, 0.4 m deep at x in [4, 5.2], [12, 13.2] ----
  - {type: wall, from: [-1.55, -1.25], to: [4.0, -1.25], height: 2.6, thickness: 0.1}
  - {type: wall, from: [4.0, -1.25], to: [4.0, -1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [4.0, -1.65], to: [5.2, -1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [5.2, -1.65], to: [5.2, -1.25], height: 2.6, thickness: 0.1}
  - {type: box, center: [4.6, -1.58, 1.02], size: [0.9, 0.04, 2.04]}      # door
  - {type: wall, from: [5.2, -1.25], to: [12.0, -1.25], height: 2.6, thickness: 0.1}
  - {type: wall, from: [12.0, -1.25], to: [12.0, -1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [12.0, -1.65], to: [13.2, -1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [13.2, -1.65], to: [13.2, -1.25], height: 2.6, thickness: 0.1}
  - {type: box, center: [12.6, -1.58, 1.02], size: [0.9, 0.04, 2.04]}     # door
  - {type: wall, from: [13.2, -1.25], to: [24.55, -1.25], height: 2.6, thickness: 0.1}

  # ---- north wall (y = 1.25), door alcoves at x in [2, 3.2], [16, 17.2] ----
  - {type: wall, from: [-1.55, 1.25], to: [2.0, 1.25], height: 2.6, thickness: 0.1}
  - {type: wall, from: [2.0, 1.25], to: [2.0, 1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [2.0, 1.65], to: [3.2, 1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [3.2, 1.65], to: [3.2, 1.25], height: 2.6, thickness: 0.1}
  - {type: box, center: [2.6, 1.58, 1.02], size: [0.9, 0.04, 2.04]}       # door
  - {type: wall, from: [3.2, 1.25], to: [16.0, 1.25], height: 2.6, thickness: 0.1}
  - {type: wall, from: [16.0, 1.25], to: [16.0, 1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [16.0, 1.65], to: [17.2, 1.65], height: 2.6, thickness: 0.1}
  - {type: wall, from: [17.2, 1.65], to: [17.2, 1.25], height: 2.6, thickness: 0.1}
  - {type: box, center: [16.6, 1.58, 1.02], size: [0.9, 0.04, 2.04]}      # door
  - {type: wall, from: [17.2, 1.25], to: [24.55, 1.25], height: 2.6, thickness: 0.1}

  # ---- handrails, 0.9 m up, 5 cm off the walls ----
  - {type: box, center: [7.5, 1.15, 0.9], size: [7.0, 0.05, 0.05]}
  - {type: box, center: [18.5, -1.15, 0.9], size: [10.0, 0.05, 0.05]}

  # ---- parked along the walls ----
  - {type: box, center: [6.0, 0.95, 0.5], size: [0.8, 0.5, 1.0]}          # trolley, north wall
  - {type: box, center: [9.5, 0.65, 0.5], size: [0.6, 0.6, 1.0]}          # parked wheelchair, 0.85 m out
  - {type: cylinder, center: [11.0, -1.0], z: [0.0, 0.7], radius: 0.18}   # bin, south wall
  - {type: box, center: [14.5, -0.6, 0.45], size: [0.5, 0.5, 0.9]}        # linen cart, 0.85 m out
  - {type: table, center: [20.5, 1.0], size: [1.2, 0.4], height: 0.45}    # bench, north wall
  - {type: box, center: [23.0, -0.95, 0.6], size: [0.6, 0.5, 1.2]}        # cabinet past the goal
