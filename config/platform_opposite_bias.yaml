# A second uncalibrated chair for the robustness matrix (issue 12, `bench matrix`): the true
# geometry the floor sees, same schema as config/platform_paper.yaml (read by
# src/simulation/platform_yaml.cpp). Against the paper chair: the radius bias on the other wheel,
# 1.3x its wheelbase error, the caster bias of the opposite sign, half the encoder resolution,
# and the odometry Kinect mounted 5 cm lower and turned 1 deg in yaw. The nominal geometry
# (wheel_radius, wheelbase) is the paper chair's; the stack is told it by
# config/chairs/opposite_bias.yaml.
wheel_radius: 0.17          # m, nominal
wheelbase: 0.56             # m, nominal
ticks_per_revolution: 2048  # half the paper chair's resolution (512 CPR x4 quadrature)

# Systematic errors (effective / nominal); the UMBmark types A (wheelbase) and B (radii).
left_radius_scale: 1.0002    # the radius bias on the other wheel
right_radius_scale: 0.9998
wheelbase_scale: 1.1144      # 1 + 0.088 * 1.3: 1.3x the paper chair's wheelbase error
# Casters swivel at every turn onset: a bias (positive here: the chair turns more) and a spread.
caster_turn_bias_deg: 0.5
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
  xyz: [0.30, 0.0, 1.05]     # 5 cm lower than the paper chair's
  rpy: [0.0, 0.20, 0.017453]  # and turned 1 deg (left) in yaw
obstacle_camera:
  xyz: [0.40, 0.0, 0.80]
  rpy: [0.0, 0.35, 0.0]
