# A third chair for the robustness matrix (issue 12, `bench matrix`): the paper chair's wheel
# errors (config/platform_paper.yaml, same schema) but a differently mounted odometry Kinect:
# 0.75 m up (not 1.10), pitched 0.35 rad down (not 0.20), 6 cm to the left and yawed 10 deg,
# so that it sees more floor and less wall (its lowest rays meet the floor 0.76 m in front of it,
# its optical axis 2.05 m; the paper mount's: 1.51 m and 5.4 m). The stack is told the mount
# by config/chairs/low_camera.yaml.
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
  xyz: [0.30, 0.06, 0.75]    # 0.75 m up, 6 cm to the left
  rpy: [0.0, 0.35, 0.174533]  # pitched 0.35 rad down, yawed 10 deg left
obstacle_camera:
  xyz: [0.40, 0.0, 0.80]
  rpy: [0.0, 0.35, 0.0]
