<!-- The paper's obstacle-avoidance experiment (V-C/D), headless: the simulated chair in the
     avoidance world, both Kinects, the odometry (with ICP + EKF for the fused scheme), the
     OctoMap mapper and the planner in the scheme's frame, the controller on that frame's pose,
     and avoid_driver, which sends the goal, measures and ends the launch.
     scheme: encoder (everything in odom, paper IV-A) | fused (in map, the ICP-updated pose, IV-B) -->
<launch>
  <arg name="scheme" default="fused"/>
  <arg name="seed" default="1"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/paper_avoidance.yaml"/>
  <arg name="platform_file" default="$(find wheelchair_nav)/config/platform_paper.yaml" doc="the simulated truth (what the floor does)"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="rate" default="1.0" doc="real-time factor (ICP online needs 1.0)"/>
  <arg name="goal_x" default="-2.5"/>
  <arg name="goal_y" default="2.5"/>
  <arg name="obstacle_x" default="-1.25"/>
  <arg name="obstacle_y" default="1.25"/>
  <arg name="obstacle_radius" default="0.25"/>
  <arg name="json" default="/tmp/avoid.json"/>
  <arg name="output_prefix" default=""/>
  <arg name="trace_bag" default="" doc="also record what explains a run (fusion verdicts, ICP results, controller and planner states, estimates, truth) here"/>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="frame" value="$(eval 'map' if scheme == 'fused' else 'odom')"/>

  <include file="$(find wheelchair_nav)/launch/sim.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="platform_file" value="$(arg platform_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <group if="$(eval scheme == 'fused')">
    <include file="$(find wheelchair_nav)/launch/icp_odometry.launch">
      <arg name="manager" value="$(arg manager)"/>
    </include>
    <include file="$(find wheelchair_nav)/launch/ekf_correction.launch">
      <arg name="chair" value="$(arg chair)"/>
      <arg name="manager" value="$(arg manager)"/>
    </include>
  </group>
  <include file="$(find wheelchair_nav)/launch/obstacle_avoidance.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="map_frame" value="$(arg frame)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/base_controller.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_frame" value="$(arg frame)"/>
    <arg name="obstacle_points" value="obstacle_camera/depth/points"/>
  </include>
  <node if="$(eval trace_bag != '')" pkg="rosbag" type="record" name="trace_recorder" output="log"
        args="--lz4 -O $(arg trace_bag) ekf_correction/fusion icp_odometry/increment controller_state planner/status ground_truth odom odom_corrected cmd_vel waypoints"/>
  <node pkg="wheelchair_nav" type="avoid_driver" name="avoid_driver" required="true" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="pose_frame" value="$(arg frame)"/>
    <param name="goal_x" value="$(arg goal_x)"/>
    <param name="goal_y" value="$(arg goal_y)"/>
    <param name="obstacle_x" value="$(arg obstacle_x)"/>
    <param name="obstacle_y" value="$(arg obstacle_y)"/>
    <param name="obstacle_radius" value="$(arg obstacle_radius)"/>
    <param name="json" value="$(arg json)"/>
    <param name="output_prefix" value="$(arg output_prefix)"/>
  </node>
</launch>
