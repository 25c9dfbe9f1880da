<!-- The ICP odometry on another computer (roslaunch <machine>): the odometry Kinect's 16-bit
     depth images cross the network instead of its clouds (README: Multi-machine, for the
     bandwidth), and become clouds there, in a manager of its own that also holds the ICP (zero
     copy again). The encoder odometry, the EKF and the controller stay on the chair.
     The remote computer needs this package built, ssh access from here (roslaunch's rule),
     and env_loader: a script there that sources its workspace, e.g. <ws>/devel/env.sh.
     address:=localhost runs it here (roslaunch does not ssh to itself). -->
<launch>
  <arg name="machine" default="icp_computer" doc="a name for the remote computer"/>
  <arg name="address" default="localhost" doc="its host name or IP"/>
  <arg name="user" default="" doc="ssh user (empty: roslaunch's default)"/>
  <arg name="env_loader" default="" doc="on the remote: e.g. /home/me/ws/devel/env.sh (empty: none, fine for localhost)"/>
  <arg name="camera" default="odom_camera"/>
  <arg name="calibrated" default="$(find wheelchair_nav)/config/icp_calibrated.yaml"/>
  <group>
    <machine if="$(eval env_loader != '' and user != '')" name="$(arg machine)" address="$(arg address)" env-loader="$(arg env_loader)" user="$(arg user)" default="true"/>
    <machine if="$(eval env_loader != '' and user == '')" name="$(arg machine)" address="$(arg address)" env-loader="$(arg env_loader)" default="true"/>
    <machine if="$(eval env_loader == '')" name="$(arg machine)" address="$(arg address)" default="true"/>
    <!-- No bond heartbeat timeout: on a starved CPU a loader that misses heartbeats would unload its
         nodelet mid-run (the odometry gone under a seated user); loaders still unload theirs on exit. -->
    <param name="/bond_disable_heartbeat_timeout" value="true"/>
    <node pkg="nodelet" type="nodelet" name="icp_manager" args="manager" output="screen">
      <param name="num_worker_threads" value="2"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="icp_depth_to_cloud" args="load wheelchair_nav/depth_to_cloud icp_manager">
      <remap from="image" to="$(arg camera)/depth/image_raw"/>
      <remap from="camera_info" to="$(arg camera)/depth/camera_info"/>
      <remap from="points" to="icp_odometry/points"/>
    </node>
    <include file="$(find wheelchair_nav)/launch/icp_odometry.launch">
      <arg name="manager" value="icp_manager"/>
      <arg name="camera" value="$(arg camera)"/>
      <arg name="points" value="icp_odometry/points"/>
      <arg name="calibrated" value="$(arg calibrated)"/>
    </include>
  </group>
</launch>
