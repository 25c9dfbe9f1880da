<!-- ICP odometry on the odometry Kinect's clouds (paper III-B). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="config" default="$(find wheelchair_nav)/config/icp_odometry.yaml"/>
  <arg name="camera" default="odom_camera"/>
  <arg name="method" default="organized_point_to_plane"/>
  <arg name="target" default="keyframe" doc="previous (the paper) | keyframe"/>
  <node pkg="nodelet" type="nodelet" name="icp_odometry" args="load wheelchair_nav/icp_odometry $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="method" value="$(arg method)"/>
    <param name="target" value="$(arg target)"/>
    <remap from="points" to="$(arg camera)/depth/points"/>
    <remap from="camera_info" to="$(arg camera)/depth/camera_info"/>
  </node>
</launch>
