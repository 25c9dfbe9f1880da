# Increment EKF (paper eqs. 5-8): the covariances, gates and frames. By default neither
# covariance is a fit: V is each registration's own (from its Hessian) and W the encoder model's
# (encoder_covariance below); covariance matching sets their level from the innovations. The
# `calibrated` choices take the four matrices of calibration_file instead (ekf_correction.launch's
# `calibration` arg, default config/covariances_calibrated.yaml, written by `./wheelchair calibrate`).
measurement_covariance: registration  # calibrated | registration | max
registration_covariance_scale: 1.0
min_inlier_ratio: 0.3
max_fitness: 2.5e-3          # m^2 (5 cm rms)
mahalanobis_gate: true
gate_probability: 0.999
degeneracy_threshold: 1.0e-2
fused_directions: all         # all | planar (x, y, yaw only; z, roll, pitch the registration's nuisance axes)
encoder_suspect_after: 4     # registrations in a row beyond the gate: the encoders are suspect, ICP corrects them (0: never)
adaptive_noise: true         # covariance matching: the recent innovations set the level of W and V (per motion type and number of constrained directions)
adaptive_window: 300         # registrations (about 10 s) the level is the median over
adaptive_min_samples: 30
covariance_interval: 0.0333333   # s the encoder covariances are for (one frame); longer increments scale them
# W, the encoders' covariance: calibrated (calibration_file's matrices, per motion type) or model
# (EncoderNoiseModel, per increment: each wheel's slip and counter ticks, and how well the
# geometry is known: the self-calibration's sigmas once it has them, these priors until then).
encoder_covariance: model
encoder_noise_wheel_noise_per_sqrt_m: 0.002  # m per sqrt(m) a wheel rolls: white travel noise (slip)
encoder_noise_wheelbase_scale_sigma: 0.05    # priors (1 sigma) of an uncalibrated chair's geometry
encoder_noise_radius_ratio_sigma: 0.01
encoder_noise_distance_scale_sigma: 0.02
encoder_noise_turn_onset_sigma: 0.035        # rad, the casters' twist at a turn's start
encoder_noise_systematic_correlation: 3.0    # s a systematic error keeps its sign (about one turn)
encoder_noise_floor_sigma: 1.0e-4            # m, rad on every axis (z, roll, pitch, sideways slip)
rotation_threshold_rad_per_m: 1.0
min_rotation_rad: 1.0e-3
map_frame: map
odom_frame: odom
base_frame: base_link
transform_tolerance: 0.1
republish_period: 0.1
fallback_after: 1.0         # s without a fused ICP increment: /diagnostics reports the encoders-only fallback
# Self-calibration (EncoderSelfCalibration): the chair's wheelbase scale, radius ratio and
# distance scale learned from the registrations the filter accepted whole; the prediction uses
# them once converged. chair_file (the profile, from the launch file's `chair` arg) gives the
# nominal wheelbase and the calibration the encoder odometry loaded; ~save_calibration (a
# std_srvs/Trigger) and save_calibration_on_shutdown write the estimate into calibration_output
# ("" : the chair profile itself).
self_calibrate: true
self_calibration_min_turning: 1.0          # rad of turning seen by ICP before the estimate is used ...
self_calibration_max_wheelbase_sigma: 0.01 # ... with the wheelbase scale known this well (1 sigma)
self_calibration_min_straight: 2.0         # m of straight driving seen by ICP before the distance scale is fitted
save_calibration_on_shutdown: false
calibration_output: ""
