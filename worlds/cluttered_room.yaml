# Cluttered office: a 7 x 7 m office full of things (desks with monitors, office and stacking
# chairs, open shelves, cabinets, bins, plants, a printer) at many heights and angles around a
# free 2 x 2 m loop area (issue 12's robustness matrix, `./wheelchair bench matrix`).
#
# Frame: world = mocap frame, z up, metres and radians. Wall inner faces at x = -2.5, 4.5 and
# y = -2.5, 4.5 (centre lines 5 cm further out). The wheelchair starts at (0, 0) facing +x and
# drives 2 x 2 m squares counter-clockwise (0,0)->(2,0)->(2,2)->(0,2); every footprint
# (radius 0.45 m) along that loop is at least 0.3 m from any object (test_world checks it), and
# nothing stands in x, y in [-0.9, 2.9] (as in mocap_lab, for drift). The clutter is what an
# office holds, not placed for ICP: thin legs, chair backs and monitors, slabs at desk height,
# open shelves, round things; chairs stand turned at odd angles.
#
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: cluttered_room
floor_z: 0.0
ceiling_z: 2.8
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  # ---- walls, a door in the west wall ----
  - {type: wall, from: [-2.55, -2.55], to: [4.55, -2.55], height: 2.5, thickness: 0.1}
  - {type: wall, from: [4.55, -2.55], to: [4.55, 4.55], height: 2.5, thickness: 0.1}
  - {type: wall, from: [4.55, 4.55], to: [-2.55, 4.55], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-2.55, 4.55], to: [-2.55, -2.55], height: 2.5, thickness: 0.1}
  - {type: box, center: [-2.48, 3.5, 1.02], size: [0.04, 0.9, 2.04]}

  # ---- west (x < -0.9): a desk with a monitor, a laptop and a PC, its chair, a filing
  #      cabinet, an open shelf with books, a bin, a coat stand by the door ----
  - {type: table, center: [-2.08, 0.5], size: [0.8, 1.6], height: 0.74}
  - {type: box, center: [-2.3, 0.45, 0.955], size: [0.05, 0.55, 0.35], yaw: 0.15}
  - {type: box, center: [-1.95, 0.95, 0.755], size: [0.25, 0.35, 0.03], yaw: -0.3}
  - {type: box, center: [-2.2, 1.05, 0.22], size: [0.45, 0.2, 0.44]}
  # office chair at the west desk: star base, gas lift, seat, backrest (facing 3.542 rad)
  - {type: cylinder, center: [-1.45, 0.45], z: [0.0, 0.1], radius: 0.3}
  - {type: cylinder, center: [-1.45, 0.45], z: [0.1, 0.42], radius: 0.035}
  - {type: box, center: [-1.45, 0.45, 0.46], size: [0.48, 0.48, 0.08], yaw: 3.542}
  - {type: box, center: [-1.229, 0.543, 0.78], size: [0.06, 0.44, 0.56], yaw: 3.542}
  - {type: box, center: [-1.3, -1.8, 0.65], size: [0.5, 0.6, 1.3], yaw: 0.3}    # filing cabinet
  # open shelf on the west wall (sides, back, four boards), books on it
  - {type: box, center: [-2.3, -2.08, 0.95], size: [0.38, 0.04, 1.9]}
  - {type: box, center: [-2.3, -0.92, 0.95], size: [0.38, 0.04, 1.9]}
  - {type: box, center: [-2.48, -1.5, 0.95], size: [0.02, 1.2, 1.9]}
  - {type: box, center: [-2.3, -1.5, 0.05], size: [0.38, 1.12, 0.03]}
  - {type: box, center: [-2.3, -1.5, 0.65], size: [0.38, 1.12, 0.03]}
  - {type: box, center: [-2.3, -1.5, 1.25], size: [0.38, 1.12, 0.03]}
  - {type: box, center: [-2.3, -1.5, 1.875], size: [0.38, 1.12, 0.03]}
  - {type: box, center: [-2.28, -1.75, 0.8], size: [0.26, 0.5, 0.27]}
  - {type: box, center: [-2.3, -1.2, 1.39], size: [0.26, 0.35, 0.25], yaw: 0.1}
  - {type: box, center: [-2.25, -1.6, 0.2], size: [0.3, 0.6, 0.3]}
  - {type: cylinder, center: [-1.15, -0.35], z: [0.0, 0.35], radius: 0.15}        # bin
  - {type: cylinder, center: [-2.2, 4.2], z: [0.0, 0.03], radius: 0.25}           # coat stand
  - {type: cylinder, center: [-2.2, 4.2], z: [0.03, 1.8], radius: 0.025}
  - {type: box, center: [-2.2, 4.2, 1.65], size: [0.5, 0.04, 0.04], yaw: 0.6}

  # ---- north (y > 2.9): a desk with two monitors under a whiteboard, its chair, a plant, a
  #      printer on a cabinet ----
  - {type: table, center: [1.0, 4.05], size: [1.6, 0.8], height: 0.74}
  - {type: box, center: [0.7, 4.3, 0.955], size: [0.55, 0.05, 0.35], yaw: -0.2}
  - {type: box, center: [1.35, 4.3, 0.955], size: [0.55, 0.05, 0.35], yaw: 0.25}
  - {type: box, center: [1.6, 3.85, 0.8], size: [0.3, 0.22, 0.12], yaw: 0.5}
  - {type: box, center: [1.0, 4.48, 1.5], size: [1.8, 0.03, 1.0]}                 # whiteboard
  # office chair at the north desk: star base, gas lift, seat, backrest (facing 1.92 rad)
  - {type: cylinder, center: [1.1, 3.35], z: [0.0, 0.1], radius: 0.3}
  - {type: cylinder, center: [1.1, 3.35], z: [0.1, 0.42], radius: 0.035}
  - {type: box, center: [1.1, 3.35, 0.46], size: [0.48, 0.48, 0.08], yaw: 1.92}
  - {type: box, center: [1.182, 3.124, 0.78], size: [0.06, 0.44, 0.56], yaw: 1.92}
  - {type: cylinder, center: [-0.3, 4.2], z: [0.0, 0.35], radius: 0.18}          # plant pot
  - {type: cylinder, center: [-0.3, 4.2], z: [0.35, 1.4], radius: 0.3}           # and foliage
  - {type: box, center: [3.3, 4.1, 0.35], size: [0.6, 0.5, 0.7]}                 # cabinet
  - {type: box, center: [3.3, 4.1, 0.85], size: [0.5, 0.45, 0.3], yaw: 0.1}      # printer

  # ---- east (x > 2.9): a desk with a monitor and a lamp, its chair pushed back and turned, a
  #      half-full open shelf, a low cabinet, a stack of boxes, a bin ----
  - {type: table, center: [4.08, 1.0], size: [0.8, 1.6], height: 0.74}
  - {type: box, center: [4.3, 1.0, 0.98], size: [0.05, 0.6, 0.38], yaw: -0.2}
  - {type: cylinder, center: [4.3, 1.6], z: [0.74, 1.15], radius: 0.02}
  - {type: cylinder, center: [4.3, 1.6], z: [1.1, 1.25], radius: 0.1}
  # office chair at the east desk, pushed back and turned: star base, gas lift, seat, backrest (facing -0.542 rad)
  - {type: cylinder, center: [3.45, 0.5], z: [0.0, 0.1], radius: 0.3}
  - {type: cylinder, center: [3.45, 0.5], z: [0.1, 0.42], radius: 0.035}
  - {type: box, center: [3.45, 0.5, 0.46], size: [0.48, 0.48, 0.08], yaw: -0.542}
  - {type: box, center: [3.244, 0.624, 0.78], size: [0.06, 0.44, 0.56], yaw: -0.542}
  # open shelf on the east wall, half full
  - {type: box, center: [4.3, 2.52, 0.75], size: [0.38, 0.04, 1.5]}
  - {type: box, center: [4.3, 3.88, 0.75], size: [0.38, 0.04, 1.5]}
  - {type: box, center: [4.48, 3.2, 0.75], size: [0.02, 1.4, 1.5]}
  - {type: box, center: [4.3, 3.2, 0.05], size: [0.38, 1.32, 0.03]}
  - {type: box, center: [4.3, 3.2, 0.75], size: [0.38, 1.32, 0.03]}
  - {type: box, center: [4.3, 3.2, 1.485], size: [0.38, 1.32, 0.03]}
  - {type: box, center: [4.28, 2.9, 0.22], size: [0.3, 0.5, 0.3]}
  - {type: box, center: [4.3, 3.5, 0.9], size: [0.28, 0.4, 0.27], yaw: -0.15}
  - {type: box, center: [4.2, -0.8, 0.4], size: [0.5, 1.2, 0.8]}                 # low cabinet
  - {type: box, center: [3.3, -1.0, 0.2], size: [0.5, 0.4, 0.4], yaw: 0.6}       # boxes
  - {type: box, center: [3.32, -0.98, 0.55], size: [0.4, 0.3, 0.3], yaw: 0.2}
  - {type: cylinder, center: [3.25, 1.95], z: [0.0, 0.35], radius: 0.15}         # bin

  # ---- south (y < -0.9): a round meeting table with two stacking chairs and a pendant lamp,
  #      a radiator, two recycling bins, an armchair in the corner ----
  - {type: cylinder, center: [1.0, -1.8], z: [0.0, 0.03], radius: 0.3}
  - {type: cylinder, center: [1.0, -1.8], z: [0.03, 0.7], radius: 0.05}
  - {type: cylinder, center: [1.0, -1.8], z: [0.7, 0.74], radius: 0.5}
  - {type: cylinder, center: [1.0, -1.8], z: [2.0, 2.12], radius: 0.25}
  # stacking chair west of the table: four legs, seat, backrest (facing 0.3 rad)
  - {type: box, center: [0.419, -1.525, 0.22], size: [0.03, 0.03, 0.44], yaw: 0.3}
  - {type: box, center: [0.525, -1.869, 0.22], size: [0.03, 0.03, 0.44], yaw: 0.3}
  - {type: box, center: [0.075, -1.631, 0.22], size: [0.03, 0.03, 0.44], yaw: 0.3}
  - {type: box, center: [0.181, -1.975, 0.22], size: [0.03, 0.03, 0.44], yaw: 0.3}
  - {type: box, center: [0.3, -1.75, 0.46], size: [0.42, 0.42, 0.04], yaw: 0.3}
  - {type: box, center: [0.109, -1.809, 0.72], size: [0.03, 0.42, 0.3], yaw: 0.3}
  # stacking chair east of the table: four legs, seat, backrest (facing 3.46 rad)
  - {type: box, center: [1.605, -1.777, 0.22], size: [0.03, 0.03, 0.44], yaw: 3.46}
  - {type: box, center: [1.493, -1.435, 0.22], size: [0.03, 0.03, 0.44], yaw: 3.46}
  - {type: box, center: [1.947, -1.665, 0.22], size: [0.03, 0.03, 0.44], yaw: 3.46}
  - {type: box, center: [1.835, -1.323, 0.22], size: [0.03, 0.03, 0.44], yaw: 3.46}
  - {type: box, center: [1.72, -1.55, 0.46], size: [0.42, 0.42, 0.04], yaw: 3.46}
  - {type: box, center: [1.91, -1.487, 0.72], size: [0.03, 0.42, 0.3], yaw: 3.46}
  - {type: box, center: [1.5, -2.42, 0.45], size: [1.6, 0.1, 0.6]}               # radiator
  - {type: cylinder, center: [2.5, -2.2], z: [0.0, 0.7], radius: 0.2}
  - {type: cylinder, center: [2.95, -2.2], z: [0.0, 0.7], radius: 0.2}
  - {type: box, center: [3.85, -1.85, 0.22], size: [0.8, 0.8, 0.44], yaw: 0.8}   # armchair
  - {type: box, center: [4.062, -2.062, 0.425], size: [0.8, 0.2, 0.85], yaw: 0.8}
