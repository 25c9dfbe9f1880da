<class_libraries>
<library path="lib/libwheelchair_nav_nodelets">
  <class name="wheelchair_nav/simulator" type="wheelchair_nav::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Simulated wheelchair lab: physics with the platform's error model, wheel encoders, two Kinect v1 depth cameras, motion-capture ground truth and /clock.</description>
  </class>
  <class name="wheelchair_nav/encoder_odometry" type="wheelchair_nav::EncoderOdometryNodelet" base_class_type="nodelet::Nodelet">
    <description>Encoder odometry, arc model (paper eq. 1): wheel_encoders to odom and tf odom to base_link.</description>
  </class>
  <class name="wheelchair_nav/base_controller" type="wheelchair_nav::BaseControllerNodelet" base_class_type="nodelet::Nodelet">
    <description>Rotate-then-translate waypoint controller closed on a tf pose source; stops on stale pose.</description>
  </class>
  <class name="wheelchair_nav/drive_watchdog" type="wheelchair_nav::DriveWatchdogNodelet" base_class_type="nodelet::Nodelet">
    <description>Between the controller's cmd_vel and the drive's drive/cmd_vel: zero after a timeout without commands. Run standalone, in a process of its own, so that a crash of the stack's manager cannot take it down.</description>
  </class>
  <class name="wheelchair_nav/evaluator" type="wheelchair_nav::EvaluatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Records estimates and ground truth; evaluates them on ~finish (JSON, TUM, CSV, TrajectoryEvaluation).</description>
  </class>
  <class name="wheelchair_nav/icp_odometry" type="wheelchair_nav::IcpOdometryNodelet" base_class_type="nodelet::Nodelet">
    <description>ICP odometry (paper III-B): registers consecutive depth clouds seeded by the encoder motion; publishes base-frame increments with the registration's covariance.</description>
  </class>
  <class name="wheelchair_nav/ekf_correction" type="wheelchair_nav::EkfCorrectionNodelet" base_class_type="nodelet::Nodelet">
    <description>Increment EKF (paper eqs. 5-8): fuses encoder and ICP increments, publishes tf map to odom and odom_corrected.</description>
  </class>
  <class name="wheelchair_nav/covariance_calibrator" type="wheelchair_nav::CovarianceCalibratorNodelet" base_class_type="nodelet::Nodelet">
    <description>Offline calibration (paper V-A/B): estimates the EKF's four covariance matrices from increment errors against motion capture.</description>
  </class>
  <class name="wheelchair_nav/obstacle_mapper" type="wheelchair_nav::ObstacleMapperNodelet" base_class_type="nodelet::Nodelet">
    <description>OctoMap of the obstacle Kinect's clouds in the map frame, projected to an inflated 2D occupancy grid; saves .bt and map_server files.</description>
  </class>
  <class name="wheelchair_nav/path_planner" type="wheelchair_nav::PathPlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>A* on the inflated grid plus OMPL smoothing; goals from move_base_simple/goal or ~make_plan; waypoints to the base controller; replans around new obstacles.</description>
  </class>
  <class name="wheelchair_nav/trajectory_paths" type="wheelchair_nav::TrajectoryPathsNodelet" base_class_type="nodelet::Nodelet">
    <description>Odometry topics (truth, encoder-only, ICP-updated) as thinned nav_msgs/Path trajectories for rviz.</description>
  </class>
  <class name="wheelchair_nav/depth_to_cloud" type="wheelchair_nav::DepthToCloudNodelet" base_class_type="nodelet::Nodelet">
    <description>A depth image (16UC1 mm or 32FC1 m) and camera_info into an organised x, y, z cloud, as depth_image_proc's point_cloud_xyz.</description>
  </class>
  <class name="wheelchair_nav/recorded_tf_filter" type="wheelchair_nav::RecordedTfFilterNodelet" base_class_type="nodelet::Nodelet">
    <description>A replayed bag's /tf without the odometry transforms the replay computes anew (odom to base_link, map to odom).</description>
  </class>
</library>
<library path="lib/libwheelchair_nav_kinect">
  <class name="wheelchair_nav/kinect_driver" type="wheelchair_nav::KinectDriverNodelet" base_class_type="nodelet::Nodelet">
    <description>Kinect v1 depth driver over libfreenect: &lt;camera&gt;/depth/image_raw (16UC1 mm or 32FC1 m) and camera_info, the link -> optical frame tf, device-lost and frame-rate diagnostics, reopening after an unplug; replays fakenect recordings.</description>
  </class>
</library>
</class_libraries>
