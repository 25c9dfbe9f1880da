# Default simulator world: an 8 x 8 m motion-capture lab, walls 2.5 m high.
#
# Frame: world = mocap frame, z up, metres and radians. The lab spans x in [-3, 5],
# y in [-4, 4] (wall centre lines). The wheelchair starts at (0, 0) facing +x and drives
# 2 x 2 m squares, clockwise (0,0)->(2,0)->(2,-2)->(0,-2) and counter-clockwise
# (0,0)->(2,0)->(2,2)->(0,2). The area x in [-0.6, 2.6], y in [-2.6, 2.6] is kept free of
# objects with at least 0.3 m margin, i.e. every footprint lies outside x in [-0.9, 2.9],
# y in [-2.9, 2.9] (test_world checks this). Furniture of several heights stands around it
# so that a camera 1 m above the floor, anywhere in the area and facing any way, sees
# structure 0.5 - 4.5 m away (test_depth_renderer checks this).
#
# Schema (see include/wheelchair_nav/simulation/world.hpp):
#   name: <string>                   floor_z: <z>            ceiling_z: <z>  (optional)
#   has_floor: true                  start: {x: .., y: .., yaw: ..}
#   objects: list of
#     {type: box, center: [x, y, z], size: [sx, sy, sz], yaw: a}         # yaw optional
#     {type: cylinder, center: [x, y], z: [z_min, z_max], radius: r}
#     {type: table, center: [x, y], size: [sx, sy], height: h, yaw: a}   # 4 cm top + 4 legs
#     {type: wall, from: [x0, y0], to: [x1, y1], height: h, thickness: t}
name: mocap_lab
floor_z: 0.0
ceiling_z: 3.0
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  # ---- walls (inner faces at x = -2.95, 4.95 and y = +-3.95) ----
  - {type: wall, from: [-3.0, -4.0], to: [5.0, -4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.0, -4.0], to: [5.0, 4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [5.0, 4.0], to: [-3.0, 4.0], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-3.0, 4.0], to: [-3.0, -4.0], height: 2.5, thickness: 0.1}

  # ---- behind the start (x < -0.9) ----
  # tall cabinet against the back wall
  - {type: box, center: [-2.65, -2.0, 1.0], size: [0.5, 1.0, 2.0]}
  # desk with a monitor and a PC tower
  - {type: table, center: [-1.4, -1.2], size: [0.8, 1.4], height: 0.75}
  - {type: box, center: [-1.65, -1.2, 0.93], size: [0.06, 0.55, 0.36]}
  - {type: box, center: [-1.5, -0.7, 0.22], size: [0.45, 0.2, 0.44]}
  # structural pillar
  - {type: cylinder, center: [-1.25, 0.4], z: [0.0, 2.5], radius: 0.15}
  # open shelf against the back wall (sides, back, four boards) with boxes on it
  - {type: box, center: [-2.75, 0.92, 0.9], size: [0.4, 0.04, 1.8]}
  - {type: box, center: [-2.75, 2.48, 0.9], size: [0.4, 0.04, 1.8]}
  - {type: box, center: [-2.94, 1.7, 0.9], size: [0.02, 1.6, 1.8]}
  - {type: box, center: [-2.75, 1.7, 0.015], size: [0.4, 1.52, 0.03]}
  - {type: box, center: [-2.75, 1.7, 0.6], size: [0.4, 1.52, 0.03]}
  - {type: box, center: [-2.75, 1.7, 1.2], size: [0.4, 1.52, 0.03]}
  - {type: box, center: [-2.75, 1.7, 1.785], size: [0.4, 1.52, 0.03]}
  - {type: box, center: [-2.72, 1.3, 0.75], size: [0.3, 0.35, 0.27]}
  - {type: box, center: [-2.78, 2.1, 1.35], size: [0.3, 0.5, 0.27]}
  # stack of crates, turned
  - {type: box, center: [-1.4, 2.4, 0.25], size: [0.6, 0.6, 0.5], yaw: 0.4}
  - {type: box, center: [-1.45, 2.35, 0.7], size: [0.4, 0.4, 0.4], yaw: -0.2}
  # turned cabinets next to the area: faces facing many ways keep ICP well conditioned
  - {type: box, center: [-1.3, -2.5, 0.5], size: [0.5, 0.5, 1.0], yaw: 0.7}
  - {type: box, center: [-1.3, 1.45, 0.6], size: [0.5, 0.5, 1.2], yaw: 0.6}
  # mocap tripod in the corner, camera on top
  - {type: cylinder, center: [-2.6, -3.6], z: [0.0, 2.2], radius: 0.04}
  - {type: box, center: [-2.6, -3.6, 2.28], size: [0.15, 0.1, 0.12], yaw: 0.8}

  # ---- ahead of the start (x > 2.9) ----
  # standing desk right ahead of the start pose
  - {type: table, center: [3.45, 0.6], size: [0.7, 1.2], height: 1.05}
  # waste bin
  - {type: cylinder, center: [3.25, -0.45], z: [0.0, 0.8], radius: 0.22}
  # free-standing open shelf, open towards -x
  - {type: box, center: [4.1, -1.18, 0.8], size: [0.4, 0.04, 1.6]}
  - {type: box, center: [4.1, 0.18, 0.8], size: [0.4, 0.04, 1.6]}
  - {type: box, center: [4.29, -0.5, 0.8], size: [0.02, 1.4, 1.6]}
  - {type: box, center: [4.1, -0.5, 0.1], size: [0.4, 1.32, 0.03]}
  - {type: box, center: [4.1, -0.5, 0.55], size: [0.4, 1.32, 0.03]}
  - {type: box, center: [4.1, -0.5, 1.05], size: [0.4, 1.32, 0.03]}
  - {type: box, center: [4.1, -0.5, 1.585], size: [0.4, 1.32, 0.03]}
  - {type: box, center: [4.15, -0.85, 0.7], size: [0.25, 0.4, 0.27]}
  # work table with a box on it
  - {type: table, center: [3.45, -2.0], size: [0.8, 1.4], height: 0.72}
  - {type: box, center: [3.55, -2.2, 0.87], size: [0.4, 0.3, 0.3], yaw: 0.5}
  # coat stand
  - {type: cylinder, center: [3.2, 1.5], z: [0.0, 1.7], radius: 0.18}
  # cabinets, turned
  - {type: box, center: [3.25, -1.0, 0.7], size: [0.35, 0.35, 1.4], yaw: 0.7}
  - {type: box, center: [3.5, 2.3, 0.6], size: [0.6, 0.9, 1.2], yaw: 0.25}
  # corner clutter
  - {type: box, center: [4.5, -3.5, 0.45], size: [0.8, 0.8, 0.9]}
  - {type: cylinder, center: [4.6, 3.6], z: [0.0, 0.7], radius: 0.2}
  - {type: cylinder, center: [4.65, 1.6], z: [0.0, 2.2], radius: 0.04}

  # ---- left of the square area (y > 2.9) ----
  - {type: table, center: [0.6, 3.45], size: [1.6, 0.7], height: 0.9}
  - {type: box, center: [0.3, 3.5, 1.05], size: [0.5, 0.35, 0.3]}
  - {type: box, center: [-0.55, 3.35, 0.75], size: [0.6, 0.6, 1.5]}
  - {type: box, center: [1.7, 3.25, 0.65], size: [0.4, 0.4, 1.3], yaw: 0.5}
  - {type: cylinder, center: [2.35, 3.35], z: [0.0, 1.1], radius: 0.25}
  - {type: box, center: [1.45, 3.92, 1.5], size: [1.8, 0.03, 1.0]}  # whiteboard on the wall

  # ---- right of the square area (y < -2.9) ----
  # long low shelf along the wall
  - {type: box, center: [0.0, -3.75, 0.6], size: [0.04, 0.4, 1.2]}
  - {type: box, center: [1.8, -3.75, 0.6], size: [0.04, 0.4, 1.2]}
  - {type: box, center: [0.9, -3.94, 0.6], size: [1.84, 0.02, 1.2]}
  - {type: box, center: [0.9, -3.75, 0.015], size: [1.76, 0.4, 0.03]}
  - {type: box, center: [0.9, -3.75, 0.6], size: [1.76, 0.4, 0.03]}
  - {type: box, center: [0.9, -3.75, 1.185], size: [1.76, 0.4, 0.03]}
  - {type: box, center: [0.5, -3.7, 0.75], size: [0.4, 0.3, 0.27]}
  - {type: box, center: [1.4, -3.72, 0.17], size: [0.5, 0.3, 0.27]}
  - {type: box, center: [1.0, -3.25, 0.5], size: [0.5, 0.4, 1.0], yaw: 0.5}
  # crates
  - {type: box, center: [2.4, -3.3, 0.25], size: [0.8, 0.6, 0.5]}
  - {type: box, center: [2.45, -3.3, 0.7], size: [0.5, 0.4, 0.4], yaw: 0.3}
  # drum
  - {type: cylinder, center: [-0.45, -3.3], z: [0.0, 0.9], radius: 0.3}
