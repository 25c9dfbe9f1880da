<!-- One square-loop experiment (paper V-A), headless: simulator, encoder odometry, the
     encoder-only controller, the evaluator, and the square driver, which ends the launch. -->
<launch>
  <arg name="loops" default="1"/>
  <arg name="side" default="2.0"/>
  <arg name="direction" default="ccw"/>
  <arg name="seed" default="1"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/mocap_lab.yaml"/>
  <arg name="platform_file" default="$(find wheelchair_nav)/config/platform_paper.yaml"/>
  <arg name="rate" default="5" doc="real-time factor (5: fast, yet every node keeps up on 2 cores)"/>
  <arg name="cameras" default="false"/>
  <arg name="output_dir" default=""/>
  <arg name="prefix" default="square"/>
  <arg name="json" default=""/>
  <arg name="manager" default="wheelchair_nav_manager"/>

  <include file="$(find wheelchair_nav)/launch/sim.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="platform_file" value="$(arg platform_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="cameras" value="$(arg cameras)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/base_controller.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_frame" value="odom"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/evaluator.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="prefix" value="$(arg prefix)"/>
    <arg name="json" value="$(arg json)"/>
    <arg name="metadata_json" value="{&quot;loops&quot;: $(arg loops), &quot;seed&quot;: $(arg seed), &quot;direction&quot;: &quot;$(arg direction)&quot;, &quot;side_m&quot;: $(arg side)}"/>
  </include>

  <node pkg="wheelchair_nav" type="square_driver" name="square_driver" required="true" output="screen">
    <param name="loops" value="$(arg loops)"/>
    <param name="side" value="$(arg side)"/>
    <param name="direction" value="$(arg direction)"/>
    <param name="pose_frame" value="odom"/>
  </node>
</launch>
