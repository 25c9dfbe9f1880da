# A chair whose systematic errors have the opposite signs to the paper chair's (the truth:
# config/platform_opposite_bias.yaml), as its user measured it: the paper chair's nominal
# geometry, a 2048-tick encoder, and the odometry Kinect mounted 5 cm lower and turned 1 deg
# to the left.
name: opposite_bias
wheel_radius: 0.17        # m, nominal
wheelbase: 0.56           # m, nominal
ticks_per_revolution: 2048
counter_bits: 32
cameras: [odom_camera, obstacle_camera]
odom_camera: {xyz: [0.30, 0.0, 1.05], rpy: [0.0, 0.20, 0.017453]}
obstacle_camera: {xyz: [0.40, 0.0, 0.80], rpy: [0.0, 0.35, 0.0]}
controller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, max_linear_acceleration: 0.3, max_angular_acceleration: 0.8}
# --- learned calibration (written by the self-calibration; absent: the nominal geometry) ---
