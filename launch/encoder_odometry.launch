<!-- Encoder odometry (paper eq. 1): wheel_encoders (or joint_states) -> odom, tf odom -> base_link. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/encoder_odometry.yaml"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="input" default="" doc="wheel_encoders or joint_states (sensor_msgs/JointState wheel angles); empty: the config's"/>
  <arg name="counter_bits" default="" doc="override the chair profile's counter width (bench faults injects a 16-bit wrap); empty: the profile's"/>
  <node pkg="nodelet" type="nodelet" name="encoder_odometry" args="$(eval ('load wheelchair_nav/encoder_odometry ' + manager) if use_nodelets else 'standalone wheelchair_nav/encoder_odometry')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <param if="$(eval input != '')" name="input" value="$(arg input)"/>
    <param if="$(eval str(counter_bits) != '')" name="counter_bits" value="$(arg counter_bits)"/>
  </node>
</launch>
