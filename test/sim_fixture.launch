<!-- The one simulator launch the behaviour tests share (like diff_drive_controller's fake
     robot): the simulated lab plus encoder odometry, with the knobs the tests turn. -->
<launch>
  <arg name="rate" default="5"/>
  <arg name="seed" default="4"/>
  <arg name="platform" default="paper"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="cameras" default="false"/>
  <arg name="encoder_counter_bits" default="32"/>
  <arg name="encoder_initial_ticks" default="0"/>
  <arg name="encoder_output" default="wheel_encoders" doc="wheel_encoders or joint_states: what the simulator publishes and the encoder odometry reads"/>
  <arg name="extrinsics_on_tf" default="[]" doc="cameras whose mount the simulator sends on /tf instead of /tf_static"/>
  <arg name="glitch_time" default="-1"/>
  <arg name="with_controller" default="true"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/mocap_lab.yaml"/>
  <arg name="fused" default="false" doc="run the ICP odometry and the EKF (needs cameras)"/>
  <arg name="pose_frame" default="odom"/>
  <arg name="obstacle_points" default="" doc="the controller's obstacle stop on this cloud (needs cameras)"/>
  <arg name="lockstep" default="false" doc="with fused: the simulator waits for each frame's EKF verdict (every frame registered, however loaded the machine)"/>
  <arg name="sim_manager" default="wheelchair_nav_manager" doc="the simulator's nodelet manager; another name runs the simulated chair in a process apart from the stack's manager (a manager crash then leaves the drive and its clock running)"/>
  <arg name="calibration_output" default="" doc="with fused: where the EKF's ~save_calibration writes the chair profile with its learned calibration"/>

  <node if="$(eval sim_manager != 'wheelchair_nav_manager')" pkg="nodelet" type="nodelet" name="wheelchair_nav_manager" args="manager" output="screen"/>
  <include file="$(find wheelchair_nav)/launch/sim.launch">
    <arg name="manager" value="$(arg sim_manager)"/>
    <arg name="chair" value="$(arg chair)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="platform" value="$(arg platform)"/>
    <arg name="cameras" value="$(eval cameras or fused)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="encoder_counter_bits" value="$(arg encoder_counter_bits)"/>
    <arg name="encoder_initial_ticks" value="$(arg encoder_initial_ticks)"/>
    <arg name="encoder_output" value="$(arg encoder_output)"/>
    <arg name="extrinsics_on_tf" value="$(arg extrinsics_on_tf)"/>
    <arg name="glitch_time" value="$(arg glitch_time)"/>
    <arg name="lockstep" value="$(eval lockstep and fused)"/>
    <arg name="lockstep_topics" value="[ekf_correction/fusion]"/>
    <arg name="lockstep_timeout" value="10.0"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="counter_bits" value="$(arg encoder_counter_bits)"/>
    <arg name="input" value="$(arg encoder_output)"/>
  </include>
  <group if="$(arg fused)">
    <include file="$(find wheelchair_nav)/launch/icp_odometry.launch"/>
    <include file="$(find wheelchair_nav)/launch/ekf_correction.launch">
      <arg name="chair" value="$(arg chair)"/>
      <arg name="calibration_output" value="$(arg calibration_output)"/>
    </include>
  </group>
  <group if="$(arg with_controller)">
    <include file="$(find wheelchair_nav)/launch/base_controller.launch">
      <arg name="chair" value="$(arg chair)"/>
      <arg name="pose_frame" value="$(arg pose_frame)"/>
      <arg name="obstacle_points" value="$(arg obstacle_points)"/>
    </include>
    <include file="$(find wheelchair_nav)/launch/evaluator.launch">
      <arg name="estimates" value="$(eval '[encoder:odom, fused:odom_corrected]' if fused else '[encoder:odom]')"/>
      <arg name="stats" value="$(arg fused)"/>
    </include>
  </group>
</launch>
