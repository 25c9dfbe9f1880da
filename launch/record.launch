<!-- Records what the offline tools and replay need, compactly: the encoder readings (counters,
     or a ros_control robot's joint_states), the depth images (not clouds: about 4x smaller) and
     both cameras' camera_info, the extrinsics (/tf_static, and /tf: a driver may publish its
     mount there; the odometry's own transforms on /tf are recorded too, and replay.launch and
     calibrate_from_bag leave them out), motion-capture truth and the commands; lz4-compressed.
     Read back by calibrate_from_bag and replay.launch (same encoder_input). -->
<launch>
  <arg name="bag" default="/tmp/wheelchair_nav.bag" doc="output file (.bag)"/>
  <arg name="encoder_input" default="wheel_encoders" doc="the encoder odometry's input: wheel_encoders (WheelEncoders counters), joint_states (sensor_msgs/JointState), or both"/>
  <arg name="encoder_topic" value="$(eval {'wheel_encoders': 'wheel_encoders', 'joint_states': 'joint_states', 'both': 'wheel_encoders joint_states'}[encoder_input])"/>
  <arg name="topics" default="$(arg encoder_topic) odom_camera/depth/image_raw odom_camera/depth/camera_info obstacle_camera/depth/image_raw obstacle_camera/depth/camera_info /tf /tf_static ground_truth cmd_vel"/>
  <arg name="duration" default="" doc="stop after this many seconds of ROS time (empty: until shut down)"/>
  <arg name="duration_flag" value="$(eval '--duration=' + str(duration) if str(duration) else '')"/>
  <node pkg="rosbag" type="record" name="recorder" args="--lz4 --buffsize 1024 $(arg duration_flag) -O $(arg bag) $(arg topics)" output="log"/>
</launch>
