# A chair with the odometry Kinect mounted low (0.75 m), 6 cm to the left, pitched 0.35 rad
# down and turned 10 deg to the left (the truth: config/platform_low_camera.yaml), as its user
# measured it; otherwise the paper chair.
name: low_camera
wheel_radius: 0.17        # m, nominal
wheelbase: 0.56           # m, nominal
ticks_per_revolution: 4096
counter_bits: 32
cameras: [odom_camera, obstacle_camera]
odom_camera: {xyz: [0.30, 0.06, 0.75], rpy: [0.0, 0.35, 0.174533]}
obstacle_camera: {xyz: [0.40, 0.0, 0.80], rpy: [0.0, 0.35, 0.0]}
controller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, max_linear_acceleration: 0.3, max_angular_acceleration: 0.8}
# --- learned calibration (written by the self-calibration; absent: the nominal geometry) ---
