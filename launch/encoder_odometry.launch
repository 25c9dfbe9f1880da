<!-- Encoder odometry (paper eq. 1): wheel_encoders -> odom, tf odom -> base_link. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="config" default="$(find wheelchair_nav)/config/encoder_odometry.yaml"/>
  <arg name="counter_bits" default="32"/>
  <node pkg="nodelet" type="nodelet" name="encoder_odometry" args="$(eval ('load wheelchair_nav/encoder_odometry ' + manager) if use_nodelets else 'standalone wheelchair_nav/encoder_odometry')" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="counter_bits" value="$(arg counter_bits)"/>
  </node>
</launch>
