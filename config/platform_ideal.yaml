# A perfectly calibrated chair: no systematic or random errors (for tests of the pipeline).
wheel_radius: 0.17
wheelbase: 0.56
ticks_per_revolution: 4096
left_radius_scale: 1.0
right_radius_scale: 1.0
wheelbase_scale: 1.0
caster_turn_bias_deg: 0.0
caster_turn_sigma_deg: 0.0
slip_variance_per_m: 0.0
cameras: [odom_camera, obstacle_camera]
odom_camera:
  xyz: [0.30, 0.0, 1.10]
  rpy: [0.0, 0.20, 0.0]
obstacle_camera:
  xyz: [0.40, 0.0, 0.80]
  rpy: [0.0, 0.35, 0.0]
