# EKF noise covariances (Mashali et al. V-A), per 30 Hz increment, row-major 6x6 in increment
# order x y z [m] roll pitch yaw [rad]: encoder = W (prediction), icp = V (measurement).
# Hand-set, not calibrated (the default is config/covariances_calibrated.yaml, from
# `./wheelchair calibrate`): the encoders' yaw is distrusted while turning (sigma 30 mrad),
# since this platform's encoder error is a systematic under-rotation that a per-increment
# filter would otherwise let through. Kept to compare with the calibration.
encoder_translation: [1.0e-06, 0, 0, 0, 0, 0,  0, 1.0e-06, 0, 0, 0, 0,  0, 0, 1.0e-06, 0, 0, 0,  0, 0, 0, 4.0e-06, 0, 0,  0, 0, 0, 0, 4.0e-06, 0,  0, 0, 0, 0, 0, 2.5e-05]
encoder_rotation: [4.0e-06, 0, 0, 0, 0, 0,  0, 4.0e-06, 0, 0, 0, 0,  0, 0, 1.0e-06, 0, 0, 0,  0, 0, 0, 4.0e-06, 0, 0,  0, 0, 0, 0, 4.0e-06, 0,  0, 0, 0, 0, 0, 9.0e-04]
icp_translation: [9.0e-06, 0, 0, 0, 0, 0,  0, 9.0e-06, 0, 0, 0, 0,  0, 0, 9.0e-06, 0, 0, 0,  0, 0, 0, 9.0e-06, 0, 0,  0, 0, 0, 0, 9.0e-06, 0,  0, 0, 0, 0, 0, 9.0e-06]
icp_rotation: [1.6e-05, 0, 0, 0, 0, 0,  0, 1.6e-05, 0, 0, 0, 0,  0, 0, 9.0e-06, 0, 0, 0,  0, 0, 0, 9.0e-06, 0, 0,  0, 0, 0, 0, 9.0e-06, 0,  0, 0, 0, 0, 0, 9.0e-06]
metadata:
  source: hand-set (see the comment above)
