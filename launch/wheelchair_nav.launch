<!-- The whole stack in one nodelet manager (zero-copy clouds): the simulator (sim:=true) or
     your drivers' topics, encoder odometry, ICP odometry + EKF correction, the OctoMap mapper
     and the planner, the base controller with its obstacle stop; optionally a recording.
     Give goals with rviz's 2D Nav Goal or on move_base_simple/goal.
     scheme: fused (control, mapping and planning on the ICP-updated map -> base_link, paper
             IV-B) | encoder (all on odom -> base_link, paper IV-A; ICP and EKF still run) -->
<launch>
  <arg name="sim" default="true" doc="true: the simulated lab; false: real drivers publish the topics"/>
  <arg name="scheme" default="fused"/>
  <arg name="record" default="false" doc="record a compact bag (launch/record.launch) to bag:="/>
  <arg name="bag" default="/tmp/wheelchair_nav.bag"/>
  <arg name="encoder_input" default="" doc="wheel_encoders (WheelEncoders counters) or joint_states (sensor_msgs/JointState wheel angles): what the encoder odometry reads (empty: config/encoder_odometry.yaml's input), the simulator publishes and record.launch records (empty: both)"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/paper_avoidance.yaml"/>
  <arg name="platform" default="paper" doc="with sim: the simulated truth, config/platform_NAME.yaml"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="seed" default="1"/>
  <arg name="rate" default="1.0"/>
  <arg name="calibration" default="$(find wheelchair_nav)/config/covariances_calibrated.yaml"/>
  <arg name="icp_calibrated" default="$(find wheelchair_nav)/config/icp_calibrated.yaml"/>
  <arg name="depth_clouds" default="true" doc="with sim:=false: make the clouds from your drivers' depth images (depth_clouds.launch)"/>
  <arg name="kinect" default="false" doc="with sim:=false: start the Kinect v1 drivers (launch/kinect.launch, libfreenect) for odom_camera (device odom_kinect_index) and obstacle_camera (obstacle_kinect_index); ignored with sim (the simulator publishes those topics)"/>
  <arg name="odom_kinect_index" default="0"/>
  <arg name="obstacle_kinect_index" default="1"/>
  <arg name="obstacle_stop" default="true" doc="the controller stops forward motion on what the obstacle Kinect sees"/>
  <arg name="map_file" default="" doc="start the obstacle map from this saved OctoMap (.bt, from obstacle_mapper/save_map); empty: an empty map"/>
  <arg name="grid_mode" default="bounds" doc="the obstacle grid: bounds (covers all that was mapped) or rolling (a window around the chair)"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/wheelchair_nav.rviz (the model and the paths are published either way)"/>
  <arg name="use_nodelets" default="true" doc="false: every nodelet in a process of its own (debugging, or spreading over machines)"/>
  <arg name="icp_machine" default="" doc="run the ICP odometry on this computer (launch/icp_remote.launch); empty: here"/>
  <arg name="icp_machine_user" default=""/>
  <arg name="icp_machine_env_loader" default="" doc="on that computer: a script sourcing its workspace"/>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="frame" value="$(eval 'map' if scheme == 'fused' else 'odom')"/>

  <include if="$(arg sim)" file="$(find wheelchair_nav)/launch/sim.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="encoder_output" value="$(eval encoder_input or 'wheel_encoders')"/>
    <arg name="platform" value="$(arg platform)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
  <!-- No bond heartbeat timeout: on a starved CPU a loader that misses heartbeats would unload its
       nodelet mid-run (the odometry gone under a seated user); loaders still unload theirs on exit. -->
  <param name="/bond_disable_heartbeat_timeout" value="true"/>
  <node if="$(eval not sim and use_nodelets)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include if="$(eval not sim and depth_clouds)" file="$(find wheelchair_nav)/launch/depth_clouds.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
  </include>
  <!-- The Kinects: in the stack's manager (each in a manager of its own with use_nodelets:=false). -->
  <include if="$(eval not sim and kinect)" file="$(find wheelchair_nav)/launch/kinect.launch">
    <arg name="camera" value="odom_camera"/>
    <arg name="device_index" value="$(arg odom_kinect_index)"/>
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(eval manager if use_nodelets else 'odom_camera_kinect_manager')"/>
    <arg name="start_manager" value="$(eval not use_nodelets)"/>
  </include>
  <include if="$(eval not sim and kinect)" file="$(find wheelchair_nav)/launch/kinect.launch">
    <arg name="camera" value="obstacle_camera"/>
    <arg name="device_index" value="$(arg obstacle_kinect_index)"/>
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(eval manager if use_nodelets else 'obstacle_camera_kinect_manager')"/>
    <arg name="start_manager" value="$(eval not use_nodelets)"/>
  </include>

  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="input" value="$(arg encoder_input)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
  </include>
  <include if="$(eval icp_machine == '')" file="$(find wheelchair_nav)/launch/icp_odometry.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="calibrated" value="$(arg icp_calibrated)"/>
  </include>
  <include unless="$(eval icp_machine == '')" file="$(find wheelchair_nav)/launch/icp_remote.launch">
    <arg name="address" value="$(arg icp_machine)"/>
    <arg name="user" value="$(arg icp_machine_user)"/>
    <arg name="env_loader" value="$(arg icp_machine_env_loader)"/>
    <arg name="calibrated" value="$(arg icp_calibrated)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/ekf_correction.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/obstacle_avoidance.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="map_frame" value="$(arg frame)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="grid_mode" value="$(arg grid_mode)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/base_controller.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="pose_frame" value="$(arg frame)"/>
    <arg name="obstacle_points" value="$(eval 'obstacle_camera/depth/points' if obstacle_stop else '')"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/rviz.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <include if="$(arg record)" file="$(find wheelchair_nav)/launch/record.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="encoder_input" value="$(eval encoder_input or 'both')"/>
  </include>
</launch>
