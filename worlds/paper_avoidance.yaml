# The paper's obstacle-avoidance scenario (V-C/D, Fig. 8): the chair starts at (0, 0) facing
# +x; the goal is (-2.5, 2.5), i.e. 135 deg to its left; a round obstacle (r = 0.25 m, 1 m high)
# stands on the straight line to it at (-1.25, 1.25). Turning towards the goal, the obstacle
# Kinect sees it; the map gets it, the path is replanned around it.
#
# Frame: world = mocap frame, z up, metres. The room spans x in [-4, 2.5], y in [-1.8, 4.5]
# (wall centre lines); furniture stands along the walls (structure for the ICP odometry), at
# least 1.2 m from the start, the goal and the line between them, except the obstacle.
# Schema: see include/wheelchair_nav/simulation/world.hpp or worlds/mocap_lab.yaml.
name: paper_avoidance
floor_z: 0.0
ceiling_z: 3.0
start: {x: 0.0, y: 0.0, yaw: 0.0}
objects:
  - {type: wall, from: [-4.0, -1.8], to: [2.5, -1.8], height: 2.5, thickness: 0.1}
  - {type: wall, from: [2.5, -1.8], to: [2.5, 4.5], height: 2.5, thickness: 0.1}
  - {type: wall, from: [2.5, 4.5], to: [-4.0, 4.5], height: 2.5, thickness: 0.1}
  - {type: wall, from: [-4.0, 4.5], to: [-4.0, -1.8], height: 2.5, thickness: 0.1}
  # furniture: whichever way the chair faces on its route, the odometry Kinect (1.1 m up,
  # pitched down, range 0.4-4 m) sees structure besides the floor
  - {type: box, center: [1.6, 1.8, 0.9], size: [0.5, 0.9, 1.8], yaw: 0.3}
  - {type: box, center: [0.8, 3.4, 0.6], size: [1.0, 0.5, 1.2], yaw: -0.2}
  - {type: table, center: [1.9, -1.2], size: [0.8, 0.8], height: 0.75}
  - {type: box, center: [-3.5, 3.9, 1.0], size: [0.6, 0.6, 2.0]}
  - {type: box, center: [-3.55, 0.4, 0.9], size: [0.5, 1.4, 1.8]}
  - {type: cylinder, center: [-2.2, -1.2], z: [0.0, 2.5], radius: 0.15}
  - {type: box, center: [-1.0, 4.1, 0.45], size: [1.2, 0.5, 0.9], yaw: 0.1}
  - {type: box, center: [0.2, -1.45, 0.4], size: [0.8, 0.5, 0.8]}
  # a bookshelf in the one gap: facing 100-106 deg from the start (the end of the first turn)
  # the Kinect saw only floor (ICP yaw unobservable, bench avoid --trace), and the encoders'
  # 9 % over-rotation went into the heading
  - {type: box, center: [-0.4, 3.3, 0.9], size: [0.8, 0.4, 1.8], yaw: 0.0}
  # the obstacle (bench avoid's obstacle_x / obstacle_y / obstacle_radius)
  - {type: cylinder, center: [-1.25, 1.25], z: [0.0, 1.0], radius: 0.25}
