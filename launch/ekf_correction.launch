<!-- Increment EKF: tf map -> odom and odom_corrected (paper III-B-2, IV-B). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/ekf_correction.yaml"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="save_calibration" default="false" doc="write the learned encoder calibration into calibration_output (default: the chair profile) on shutdown"/>
  <arg name="calibration_output" default="" doc="where ~save_calibration and the shutdown save write the profile with its calibration; empty: the chair profile itself"/>
  <arg name="calibration" default="$(find wheelchair_nav)/config/covariances_calibrated.yaml" doc="the four covariance matrices (calibrate_from_bag writes them)"/>
  <node pkg="nodelet" type="nodelet" name="ekf_correction" args="$(eval ('load wheelchair_nav/ekf_correction ' + manager) if use_nodelets else 'standalone wheelchair_nav/ekf_correction')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="calibration_file" value="$(arg calibration)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <param name="save_calibration_on_shutdown" value="$(arg save_calibration)"/>
    <param name="calibration_output" value="$(arg calibration_output)"/>
  </node>
</launch>
