<!-- Rotate-then-translate base controller; pose_frame odom = encoder-only scheme (IV-A),
     map = ICP-updated scheme (IV-B). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="config" default="$(find wheelchair_nav)/config/base_controller.yaml"/>
  <arg name="pose_frame" default="odom"/>
  <node pkg="nodelet" type="nodelet" name="base_controller" args="load wheelchair_nav/base_controller $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
  </node>
</launch>
