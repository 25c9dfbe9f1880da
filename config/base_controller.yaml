# Rotate-then-translate controller (paper IV-A). Its velocity and acceleration limits are the
# chair's: the controller block of the chair profile (private parameter chair_file, launch arg
# chair); dynamic_reconfigure tunes them live.
min_linear_velocity: 0.03
min_angular_velocity: 0.05
rotation_gain: 1.5
translation_gain: 0.8
heading_correction_gain: 1.0
rotate_tolerance: 0.01
realign_threshold: 0.35
position_tolerance: 0.02
final_heading_tolerance: 0.01
control_rate: 20.0
pose_timeout: 0.5
future_tolerance: 0.2       # s: a pose or obstacle cloud stamped further ahead of the clock is stale (a driver's clock off)
clock_timeout: 0.5          # s (wall) with sim time standing still (a paused simulator or bag): a zero velocity is sent
base_frame: base_link
# Obstacle stop (with the launch arg obstacle_points): forward motion stops when the obstacle
# Kinect sees something within stop_distance ahead of the footprint, in a corridor of the
# chair's width (held until a new goal), or when its cloud is older than obstacle_timeout.
# The Kinect (0.4 m ahead of base_link) is blind nearer than 0.5 m, i.e. 0.45 m ahead of the
# footprint: stop_distance must exceed that by the braking distance (0.15 m at 0.3 m/s). It must
# also cover the stopping distance v (obstacle_timeout + 1/control_rate) + v^2/2a at the limits
# in force: checked at start-up (fatal) and at each reconfigure (refused).
stop_distance: 0.65
footprint_front: 0.45
corridor_half_width: 0.40
obstacle_height_min: 0.10
obstacle_height_max: 1.50
obstacle_min_points: 15
obstacle_min_valid_fraction: 0.1  # a cloud with fewer valid points (covered lens, all NaN, empty) is no view: it ages out
obstacle_timeout: 0.5
obstacle_stride: 4
# Paths on `waypoints` (header.stamp: when made; 0: a hand-made path, no age): one stamped before
# the controller started (a latched old goal), older than max_path_age or ahead of now is refused.
max_path_age: 2.0           # s
# While driving, the pose (or the transform the path was converted with, e.g. map -> odom) moving
# farther between ticks than the limits allow plus these: "pose jumped", stopped until a new path.
pose_jump_distance: 0.10    # m
pose_jump_angle: 0.10       # rad
