<!-- The planner rostests' setup (planner_goals, move_base_action): the simulator fixture on
     the ideal platform at twice real time and the path planner on the encoder odometry
     (map_frame odom), which plans on the grid the test publishes itself. -->
<launch>
  <include file="$(find wheelchair_nav)/test/sim_fixture.launch">
    <arg name="platform" value="ideal"/>
    <arg name="rate" value="2"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="path_planner" args="load wheelchair_nav/path_planner wheelchair_nav_manager">
    <rosparam command="load" file="$(find wheelchair_nav)/config/path_planner.yaml"/>
    <param name="map_frame" value="odom"/>
  </node>
</launch>
