# OctoMap of the obstacle Kinect (paper V-C) and its 2D projection for the planner.
resolution: 0.05          # m, voxel side and grid cell
max_range: 3.5            # m; rays are cast this far (Kinect v1 depth steps exceed a voxel beyond)
discretize: true          # one ray per end-point voxel (OctoMap's option): ~10x faster
stride: 2                 # every 2nd pixel of every 2nd row of the organised cloud
height_min: 0.10          # m above the map's z = 0: the floor is below it
height_max: 1.50          # m: the chair and its user
inflation_radius: 0.55    # m: footprint radius (0.45) + safety margin (0.10)
# The grid: bounds = it covers everything mapped (growing from the start extent below, in
# chunks), rolling = a square window around the chair (cells falling out are dropped from the
# grid; the OctoMap keeps them and they come back when the chair does).
grid_mode: bounds
grid_chunk: 4.0           # m: extents snap to multiples of this; a growing grid gains >= half of it
rolling_window_size: 16.0 # m, with grid_mode rolling (rounded up to chunks)
max_grid_cells: 4000000   # per grid: 10 000 m^2 at 5 cm (e.g. 400 x 25 m); past it a bounds grid rolls
map_min_x: -6.0           # m: the start extent (a bounds grid grows from it)
map_min_y: -6.0
map_max_x: 6.0
map_max_y: 6.0
map_file: ""              # an OctoMap (.bt, e.g. from ~save_map) to start from; empty: an empty map
map_frame: map
tf_queue_size: 5          # clouds waiting for map -> camera to cover their stamp (tf2_ros::MessageFilter)
future_stamp_tolerance: 0.5  # s: a cloud stamped further ahead of the clock is refused
publish_period: 0.5       # s between grid publications
save_prefix: /tmp/wheelchair_nav_map   # ~save_map (wheelchair_nav/SaveMap, empty prefix) writes PREFIX.bt, PREFIX.yaml, PREFIX.pgm
