# Encoder odometry. The chair facts (wheel_radius, wheelbase, ticks_per_revolution,
# counter_bits, and the learned calibration) are in the chair profile, the private parameter
# chair_file (config/chairs/<name>.yaml, launch arg chair); counter_bits may be overridden here
# or by the launch arg counter_bits.
max_wheel_speed: 3.0        # m/s; faster apparent wheel motion is a glitch
max_consecutive_rejections: 5
wheel_noise_coeff: 1.0e-4   # m; wheel travel variance per metre (covariance model)
stuck_wheel_travel: 0.3     # m the other wheel rolls while one counter stands still: reported (a stuck counter, or a turn about that wheel)
max_reorder: 0.5            # s; a reading up to this much older than the last is out of order (ignored), older: time jumped back (reset)
stall_timeout: 0.5          # s
future_tolerance: 0.2       # s; a reading stamped further ahead of the clock is refused (its ticks come with the next good one)
odom_frame: odom
base_frame: base_link
publish_tf: true
expected_rate: 100.0        # Hz of the readings, for /diagnostics (WARN outside half to double)
# The readings: wheel_encoders (this package's WheelEncoders, tick counters) or joint_states
# (sensor_msgs/JointState wheel positions in rad, e.g. from ros_control; then
# the chair profile's ticks_per_revolution must be set: the resolution the positions are quantised to).
input: wheel_encoders
left_wheel_joint: left_wheel_joint
right_wheel_joint: right_wheel_joint
