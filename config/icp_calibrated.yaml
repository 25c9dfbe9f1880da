# What calibration measured for the ICP odometry, loaded after config/icp_odometry.yaml
# (icp_odometry.launch arg calibrated): only measured values belong here, no tuning knob (those
# are icp_odometry.yaml's). The ICP has no measured parameter today: its noise model and the
# EKF's covariances are config/covariances_calibrated.yaml's. The registration keys the last
# search found (calibrate_from_bag --search on bag /tmp/x/calib_seed11_2loops.bag, 2026-12-12,
# window 15; seed 11 is not one of the evaluation seeds 1-5) are icp_odometry.yaml's values.
{}
