<!-- Replays a recording (launch/record.launch's topics) with its clock and re-runs the odometry
     on it: encoder odometry from its encoders, ICP odometry and the EKF from its depth images
     (through depth_to_cloud), and evaluates both estimates against its ground truth when the
     bag has it: when the bag ends (or on Ctrl-C), or on `rosservice call /evaluator/finish`
     (which also publishes evaluation/encoder and evaluation/fused), it writes JSON, TUM and CSV
     into output_dir.
     The bag's /tf goes through recorded_tf_filter: a driver's camera mounts pass, the recorded
     odom -> base_link and map -> odom do not (the replay computes them anew).
     A bag played with loop:=true jumps back in time at each pass: every node starts over. -->
<launch>
  <arg name="bag" default="/tmp/wheelchair_nav.bag" doc="the recording to play (record.launch writes one)"/>
  <arg name="rate" default="1.0" doc="playback speed (ICP must keep up: 1.0 on 2 cores)"/>
  <arg name="start" default="0.0" doc="s into the bag to start at"/>
  <arg name="loop" default="false"/>
  <arg name="evaluate" default="true" doc="compare with the bag's ground_truth"/>
  <arg name="output_dir" default=""/>
  <arg name="json" default=""/>
  <arg name="encoder_input" default="" doc="wheel_encoders or joint_states, as recorded (record.launch encoder_input); empty: config/encoder_odometry.yaml's input"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="calibration" default="$(find wheelchair_nav)/config/covariances_calibrated.yaml"/>
  <arg name="icp_calibrated" default="$(find wheelchair_nav)/config/icp_calibrated.yaml"/>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="loop_flag" value="$(eval '--loop' if loop else '')"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" output="screen" required="$(eval not loop)"
        args="--clock --rate $(arg rate) --start $(arg start) $(arg loop_flag) $(arg bag)">
    <remap from="/tf" to="recorded/tf"/>
  </node>
  <!-- No bond heartbeat timeout: on a starved CPU a loader that misses heartbeats would unload its
       nodelet mid-run (the odometry gone under a seated user); loaders still unload theirs on exit. -->
  <param name="/bond_disable_heartbeat_timeout" value="true"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="4"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="recorded_tf_filter" args="load wheelchair_nav/recorded_tf_filter $(arg manager)">
    <remap from="tf_in" to="recorded/tf"/>
  </node>
  <include file="$(find wheelchair_nav)/launch/depth_clouds.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="input" value="$(arg encoder_input)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/icp_odometry.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="calibrated" value="$(arg icp_calibrated)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/ekf_correction.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>
  <include if="$(arg evaluate)" file="$(find wheelchair_nav)/launch/evaluator.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="estimates" value="[encoder:odom, fused:odom_corrected]"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="json" value="$(arg json)"/>
    <arg name="prefix" value="replay"/>
    <arg name="finish_on_shutdown" value="true"/>
  </include>
</launch>
