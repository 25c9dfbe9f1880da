<!-- Records what the offline tools and replay need, compactly: encoder counters, the depth
     images (not clouds: about 4x smaller), camera info, the static extrinsics, motion-capture
     truth and the commands; lz4-compressed. Read back by calibrate_from_bag. -->
<launch>
  <arg name="bag" default="/tmp/wheelchair_nav.bag" doc="output file (.bag)"/>
  <arg name="topics" default="wheel_encoders odom_camera/depth/image_raw odom_camera/depth/camera_info obstacle_camera/depth/image_raw obstacle_camera/depth/camera_info /tf_static ground_truth cmd_vel"/>
  <arg name="duration" default="" doc="stop after this many seconds of ROS time (empty: until shut down)"/>
  <arg name="duration_flag" value="$(eval '--duration=' + str(duration) if str(duration) else '')"/>
  <node pkg="rosbag" type="record" name="recorder" args="--lz4 --buffsize 1024 $(arg duration_flag) -O $(arg bag) $(arg topics)" output="log"/>
</launch>
