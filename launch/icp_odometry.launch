<!-- ICP odometry on the odometry Kinect's clouds (paper III-B). Parameters: config (the
     documented defaults and frames), then calibrated (the registration keys that
     calibrate_from_bag found, overriding config's; "" for none), then method / target when
     given. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/icp_odometry.yaml"/>
  <arg name="calibrated" default="$(find wheelchair_nav)/config/icp_calibrated.yaml"/>
  <arg name="camera" default="odom_camera"/>
  <arg name="points" default="$(arg camera)/depth/points" doc="the cloud topic (icp_remote.launch makes its own)"/>
  <arg name="method" default="" doc="organized_point_to_plane | point_to_point (the paper) | point_to_plane | gicp; empty: from the files"/>
  <arg name="target" default="" doc="previous (the paper) | keyframe; empty: from the files"/>
  <node pkg="nodelet" type="nodelet" name="icp_odometry" args="$(eval ('load wheelchair_nav/icp_odometry ' + manager) if use_nodelets else 'standalone wheelchair_nav/icp_odometry')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval calibrated != '')" command="load" file="$(arg calibrated)"/>
    <param if="$(eval method != '')" name="method" value="$(arg method)"/>
    <param if="$(eval target != '')" name="target" value="$(arg target)"/>
    <remap from="points" to="$(arg points)"/>
    <remap from="camera_info" to="$(arg camera)/depth/camera_info"/>
  </node>
</launch>
