# ICP odometry parameters from calibrate_from_bag (bag /tmp/x/calib_seed11_2loops.bag, 2026-12-12, window 15).
# Made by: ./wheelchair bench square --mode offline --loops 2 --seed 11 --record /tmp/calib.bag
#          ./wheelchair calibrate /tmp/calib.bag --icp-calibrated "" --calibration config/covariances_default.yaml \
#              --search --budget-ms 8 --output-icp config/icp_calibrated.yaml
# (seed 11: not one of the evaluation seeds 1-5).
# Load after config/icp_odometry.yaml (icp_odometry.launch arg calibrated), overriding its keys.
method: organized_point_to_plane
min_range: 0.4
max_range: 5   # not searched; 4 m (icp_odometry.yaml's old value) cut the walls a low camera sees (issue 12)
downsample: stride
stride: 4
voxel_size: 0.02
compute_normals: true
max_iterations: 15
max_correspondence_distance: 0.2
transformation_epsilon: 1e-08
convergence_translation: 0.0001
convergence_rotation: 0.0001
min_inlier_ratio: 0.5
min_correspondences: 50
target: keyframe
keyframe_distance: 0.15
keyframe_angle_deg: 8
