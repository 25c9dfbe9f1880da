# Rotate-then-translate controller (paper IV-A), at the experiments' slow speeds.
max_linear_velocity: 0.3
max_angular_velocity: 0.5
max_linear_acceleration: 0.3
max_angular_acceleration: 0.8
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
base_frame: base_link
