<!-- Increment EKF: tf map -> odom and odom_corrected (paper III-B-2, IV-B). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/ekf_correction.yaml"/>
  <arg name="calibration" default="$(find wheelchair_nav)/config/covariances_calibrated.yaml" doc="the four covariance matrices (calibrate_from_bag writes them)"/>
  <node pkg="nodelet" type="nodelet" name="ekf_correction" args="$(eval ('load wheelchair_nav/ekf_correction ' + manager) if use_nodelets else 'standalone wheelchair_nav/ekf_correction')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="calibration_file" value="$(arg calibration)"/>
  </node>
</launch>
