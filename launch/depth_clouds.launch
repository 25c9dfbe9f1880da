<!-- Each Kinect's depth image into an organised cloud (wheelchair_nav/depth_to_cloud, which
     does what depth_image_proc's point_cloud_xyz does: two of those starting at once in one
     manager crashed it now and then, in image_transport's plugin loading), the path a real
     Kinect driver's output takes too. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="cameras" default="true" doc="false: no clouds (for sim.launch's cameras:=false)"/>
  <group if="$(arg cameras)">
    <node pkg="nodelet" type="nodelet" name="odom_camera_depth_to_cloud"
          args="$(eval ('load wheelchair_nav/depth_to_cloud ' + manager) if use_nodelets else 'standalone wheelchair_nav/depth_to_cloud')">
      <remap from="image" to="odom_camera/depth/image_raw"/>
      <remap from="camera_info" to="odom_camera/depth/camera_info"/>
      <remap from="points" to="odom_camera/depth/points"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="obstacle_camera_depth_to_cloud"
          args="$(eval ('load wheelchair_nav/depth_to_cloud ' + manager) if use_nodelets else 'standalone wheelchair_nav/depth_to_cloud')">
      <remap from="image" to="obstacle_camera/depth/image_raw"/>
      <remap from="camera_info" to="obstacle_camera/depth/camera_info"/>
      <remap from="points" to="obstacle_camera/depth/points"/>
    </node>
  </group>
</launch>
