# The paper's uncalibrated power wheelchair (Mashali et al., section III/V): nominal geometry
# as the odometry is told it, the true effective geometry the floor sees, and the drive.
# Tuned so that encoder-only odometry after one 2 x 2 m square loop is off by 8-12 % of the
# distance and 6-9 % of the rotation (paper: 0.8 m after ~8 m, 27 deg after 360 deg);
# `./wheelchair bench square` measures it. The random parts draw from seeded streams of their
# own (slip per physics step, casters per pivot), so a seed reproduces its run.
wheel_radius: 0.17          # m, nominal
wheelbase: 0.56             # m, nominal
ticks_per_revolution: 4096  # H5 optical shaft encoder, 1024 CPR x4 quadrature

# Systematic errors (effective / nominal); the UMBmark types A (wheelbase) and B (radii).
left_radius_scale: 0.9998
right_radius_scale: 1.0002
wheelbase_scale: 1.088
# Casters swivel at every turn onset: a bias (negative: the chair turns less) and a spread.
caster_turn_bias_deg: -0.5
caster_turn_sigma_deg: 0.3
caster_settle_time: 0.5
# Non-systematic: wheel slip, variance of each wheel's ground travel per metre rolled.
slip_variance_per_m: 5.0e-6

# The drive (a power-chair controller with lag, limits, deadband and a watchdog).
max_linear_velocity: 0.6
max_angular_velocity: 1.0
max_linear_acceleration: 0.5
max_angular_acceleration: 1.5
lag_time_constant: 0.15
deadband_linear: 0.02
deadband_angular: 0.03
command_timeout: 0.5

# Kinect v1 mounts: <name>_link in base_link (x forward, z up; rpy in rad). Intrinsics and
# noise default to the Kinect v1 (640 x 480, f = 525 px, 0.5-4.5 m, sigma = 1.425e-3 z^2).
cameras: [odom_camera, obstacle_camera]
odom_camera:
  xyz: [0.30, 0.0, 1.10]
  rpy: [0.0, 0.20, 0.0]
obstacle_camera:
  xyz: [0.40, 0.0, 0.80]
  rpy: [0.0, 0.35, 0.0]
