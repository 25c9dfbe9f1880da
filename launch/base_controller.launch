<!-- Rotate-then-translate base controller; pose_frame odom = encoder-only scheme (IV-A),
     map = ICP-updated scheme (IV-B). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/base_controller.yaml"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair (its controller block: the limits)"/>
  <arg name="pose_frame" default="odom"/>
  <arg name="obstacle_points" default="" doc="the obstacle Kinect's cloud (e.g. obstacle_camera/depth/points): stop before obstacles and when it goes stale; empty: no obstacle stop"/>
  <arg name="drive_watchdog" default="true" doc="run the drive watchdog (launch/drive_watchdog.launch): the drive listens to drive/cmd_vel, zero when cmd_vel falls silent"/>
  <include if="$(arg drive_watchdog)" file="$(find wheelchair_nav)/launch/drive_watchdog.launch">
    <arg name="chair" value="$(arg chair)"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="base_controller" args="$(eval ('load wheelchair_nav/base_controller ' + manager) if use_nodelets else 'standalone wheelchair_nav/base_controller')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
    <param name="obstacle_points" value="$(arg obstacle_points)"/>
  </node>
</launch>
