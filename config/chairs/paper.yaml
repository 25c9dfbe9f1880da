# The paper's power wheelchair (Mashali et al.) as its user measured it: what the software is
# told (encoder odometry, tf_static of the Kinect mounts, the URDF, the controller's limits).
# The simulator's truth is config/platform_paper.yaml, a separate file the software never reads.
name: paper
wheel_radius: 0.17        # m, nominal
wheelbase: 0.56           # m, nominal (distance between the drive wheels)
ticks_per_revolution: 4096  # H5 optical shaft encoder, 1024 CPR x4 quadrature (0: from each message)
counter_bits: 32          # width of the hardware counters (they wrap at 2^bits)
# The Kinects: <name>_link in base_link (x forward, z up; rpy in rad), as measured.
cameras: [odom_camera, obstacle_camera]
odom_camera: {xyz: [0.30, 0.0, 1.10], rpy: [0.0, 0.20, 0.0]}
obstacle_camera: {xyz: [0.40, 0.0, 0.80], rpy: [0.0, 0.35, 0.0]}
# The rotate-then-translate controller's limits (m/s, rad/s, m/s^2, rad/s^2), at the
# experiments' slow speeds.
controller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, max_linear_acceleration: 0.3, max_angular_acceleration: 0.8}
# --- learned calibration (written by the self-calibration; absent: the nominal geometry) ---
