# OctoMap of the obstacle Kinect (paper V-C) and its 2D projection for the planner.
resolution: 0.05          # m, voxel side and grid cell
max_range: 3.5            # m; rays are cast this far (Kinect v1 depth steps exceed a voxel beyond)
discretize: true          # one ray per end-point voxel (OctoMap's option): ~10x faster
stride: 2                 # every 2nd pixel of every 2nd row of the organised cloud
height_min: 0.10          # m above the map's z = 0: the floor is below it
height_max: 1.50          # m: the chair and its user
inflation_radius: 0.55    # m: footprint radius (0.45) + safety margin (0.10)
map_min_x: -6.0
map_min_y: -6.0
map_max_x: 6.0
map_max_y: 6.0
map_frame: map
tf_queue_size: 5          # clouds waiting for map -> camera to cover their stamp (tf2_ros::MessageFilter)
future_stamp_tolerance: 0.5  # s: a cloud stamped further ahead of the clock is refused
publish_period: 0.5       # s between grid publications
save_prefix: /tmp/wheelchair_nav_map   # ~save_map writes PREFIX.bt, PREFIX.yaml, PREFIX.pgm
