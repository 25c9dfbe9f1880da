<!-- Obstacle avoidance (paper V-C): the OctoMap mapper on the obstacle Kinect's clouds and the
     A* + OMPL planner, whose waypoints drive the base controller. Goals: rviz's 2D Nav Goal
     (move_base_simple/goal) or ~make_plan. map_file:= starts from a map saved with
     `rosservice call /obstacle_mapper/save_map "prefix: /tmp/ward"` (writes /tmp/ward.bt). -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="camera" default="obstacle_camera"/>
  <arg name="map_frame" default="map" doc="map (ICP-updated pose places obstacles) or odom (encoders only)"/>
  <arg name="map_file" default="" doc="start the mapper from this saved OctoMap (.bt, from obstacle_mapper/save_map); empty: an empty map"/>
  <arg name="grid_mode" default="bounds" doc="bounds: the grid covers all that was mapped; rolling: a window around the chair (config/obstacle_mapper.yaml)"/>
  <node pkg="nodelet" type="nodelet" name="obstacle_mapper" args="$(eval ('load wheelchair_nav/obstacle_mapper ' + manager) if use_nodelets else 'standalone wheelchair_nav/obstacle_mapper')" output="screen">
    <rosparam command="load" file="$(find wheelchair_nav)/config/obstacle_mapper.yaml"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="grid_mode" value="$(arg grid_mode)"/>
    <remap from="points" to="$(arg camera)/depth/points"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="path_planner" args="$(eval ('load wheelchair_nav/path_planner ' + manager) if use_nodelets else 'standalone wheelchair_nav/path_planner')" output="screen">
    <rosparam command="load" file="$(find wheelchair_nav)/config/path_planner.yaml"/>
    <param name="map_frame" value="$(arg map_frame)"/>
  </node>
</launch>
