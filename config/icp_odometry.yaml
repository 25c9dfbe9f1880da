# ICP odometry on the odometry Kinect. The default method registers the organised cloud by
# projective association and point-to-plane Gauss-Newton inside PCL's registration framework;
# `point_to_point` is the paper's pcl::IterativeClosestPoint, `gicp` PCL's GICP. These are what
# the launched stack runs (IcpConfig{} says the same; test_shipped_config_defaults checks it).
method: organized_point_to_plane
min_range: 0.4              # m
max_range: 5.0              # m: the Kinect v1's working range; far points weigh little (noise ~ z^2) but keep walls in view
downsample: stride          # stride (keeps the grid organised) | voxel | none
stride: 4                   # pixels
voxel_size: 0.02            # m, for downsample: voxel
compute_normals: true
max_iterations: 15
max_correspondence_distance: 0.2    # m
transformation_epsilon: 1.0e-8
convergence_translation: 1.0e-4   # m: a step moving less than this ...
convergence_rotation: 1.0e-4      # rad: ... and turning less than this has converged
min_inlier_ratio: 0.5
min_correspondences: 50
target: keyframe            # previous (the paper) | keyframe (10x less drift in bench icp)
keyframe_distance: 0.15     # m
keyframe_angle_deg: 8.0
intrinsics_from_camera_info: true
base_frame: base_link
odom_frame: odom            # empty: no odometry prior (hand-held camera): last increment
# (clouds wait in a tf2_ros::MessageFilter until odom covers their stamp: no tf timeout)
expected_rate: 30.0         # Hz of the clouds, for /diagnostics (WARN outside half to double)
cloud_timeout: 1.0          # s without a cloud: ERROR in /diagnostics (the EKF falls back to encoders)
cloud_queue_size: 2         # clouds waiting for the registration: online, a slow one skips to the newest
future_stamp_tolerance: 0.5 # s: a cloud stamped further ahead of the clock is refused (it would hold the tf queue)
# Live tuning (dynamic_reconfigure, cfg/IcpOdometry.cfg): max_iterations, max_correspondence_distance,
# convergence_*, min_inlier_ratio, min_correspondences, keyframe_distance, keyframe_angle_deg.
