<!-- The simulated wheelchair lab: simulator nodelet (physics, encoders, Kinects, motion
     capture, /clock) and depth_to_cloud turning each Kinect's depth image into a cloud
     (depth_clouds.launch), the same path a real Kinect driver's output takes. Everything loads
     into one manager. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="start_manager" default="true"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/mocap_lab.yaml" doc="world YAML file"/>
  <arg name="platform" default="paper" doc="platform profile name: config/platform_NAME.yaml"/>
  <arg name="platform_file" default="$(find wheelchair_nav)/config/platform_$(arg platform).yaml"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told: its Kinect mounts are published on tf_static (the platform file is the truth, rendered)"/>
  <arg name="seed" default="1"/>
  <arg name="rate" default="1.0" doc="real-time factor; 0 runs as fast as possible"/>
  <arg name="cameras" default="true" doc="render the two Kinects (and make clouds)"/>
  <arg name="encoder_counter_bits" default="32"/>
  <arg name="encoder_initial_ticks" default="0"/>
  <arg name="encoder_output" default="wheel_encoders" doc="wheel_encoders (counters), joint_states (sensor_msgs/JointState wheel angles, as ros_control) or both"/>
  <arg name="extrinsics_on_tf" default="[]" doc="cameras whose mount goes on /tf with each frame (as some drivers do) instead of /tf_static, e.g. [odom_camera]"/>
  <arg name="glitch_time" default="-1" doc="sim seconds at which one absurd encoder jump is injected"/>
  <arg name="faults" default="[]" doc="injected faults, [type:start:duration, ...] (include/wheelchair_nav/simulation/fault_schedule.hpp)"/>
  <arg name="lockstep" default="false" doc="wait after each camera frame until lockstep_topics caught up"/>
  <arg name="lockstep_topics" default="[odom_camera/depth/points, obstacle_camera/depth/points]"/>
  <arg name="lockstep_timeout" default="1.0" doc="wall s to wait for the lockstep topics before going on"/>
  <arg name="drive_topic" default="drive/cmd_vel" doc="what the simulated drive obeys: the drive watchdog's output (base_controller.launch runs it)"/>
  <!-- The drivers' clocks (issue 23; s; default: exact stamps): each Kinect stamps a frame on arrival,
       exposure + latency + jitter, a frame now and then lost or late; the encoders with their own jitter. -->
  <arg name="camera_latency" default="0" doc="s from a frame's exposure to its arrival, which the driver stamps (e.g. 0.03-0.08)"/>
  <arg name="camera_jitter" default="0" doc="s, std of the frame stamps' jitter (Gaussian cut at 3 sigma; e.g. 0.003)"/>
  <arg name="camera_drop_probability" default="0" doc="per frame: lost on the way"/>
  <arg name="camera_late_probability" default="0" doc="per frame: arrives camera_late_delay later (later frames wait for it)"/>
  <arg name="camera_late_delay" default="0.1" doc="s"/>
  <arg name="encoder_jitter" default="0" doc="s, std of the encoder stamps' jitter (e.g. 0.002)"/>
  <arg name="clock_offset" default="0" doc="s the cameras' clock is ahead of the encoders' (two computers)"/>

  <param name="/use_sim_time" value="true"/>
  <!-- No bond heartbeat timeout: on a starved CPU a loader that misses heartbeats would unload its
       nodelet mid-run (the odometry gone under a seated user); loaders still unload theirs on exit. -->
  <param name="/bond_disable_heartbeat_timeout" value="true"/>
  <node if="$(eval start_manager and use_nodelets)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="4"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="simulator" args="$(eval ('load wheelchair_nav/simulator ' + manager) if use_nodelets else 'standalone wheelchair_nav/simulator')" output="screen">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="cameras_enabled" value="$(arg cameras)"/>
    <param name="encoder_counter_bits" value="$(arg encoder_counter_bits)"/>
    <param name="encoder_initial_ticks" value="$(arg encoder_initial_ticks)"/>
    <param name="encoder_output" value="$(arg encoder_output)"/>
    <rosparam param="extrinsics_on_tf" subst_value="true">$(arg extrinsics_on_tf)</rosparam>
    <param name="glitch_time" value="$(arg glitch_time)"/>
    <rosparam param="faults" subst_value="true">$(arg faults)</rosparam>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <remap from="cmd_vel" to="$(arg drive_topic)"/>
    <rosparam param="lockstep_topics" subst_value="true">$(arg lockstep_topics)</rosparam>
    <param name="camera_latency" type="double" value="$(arg camera_latency)"/>
    <param name="camera_jitter" type="double" value="$(arg camera_jitter)"/>
    <param name="camera_drop_probability" type="double" value="$(arg camera_drop_probability)"/>
    <param name="camera_late_probability" type="double" value="$(arg camera_late_probability)"/>
    <param name="camera_late_delay" type="double" value="$(arg camera_late_delay)"/>
    <param name="encoder_jitter" type="double" value="$(arg encoder_jitter)"/>
    <param name="clock_offset" type="double" value="$(arg clock_offset)"/>
  </node>

  <include file="$(find wheelchair_nav)/launch/depth_clouds.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="cameras" value="$(arg cameras)"/>
  </include>
</launch>
