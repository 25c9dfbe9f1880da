<!-- depth_image_proc turning each Kinect's depth image into an organised cloud, the path a
     real Kinect driver's output takes too. depth_image_proc resolves camera_info beside the
     (remapped) image topic. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="cameras" default="true" doc="false: no clouds (for sim.launch's cameras:=false)"/>
  <group if="$(arg cameras)">
    <node pkg="nodelet" type="nodelet" name="odom_camera_point_cloud_xyz"
          args="$(eval ('load depth_image_proc/point_cloud_xyz ' + manager) if use_nodelets else 'standalone depth_image_proc/point_cloud_xyz')">
      <remap from="image_rect" to="odom_camera/depth/image_raw"/>
      <remap from="points" to="odom_camera/depth/points"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="obstacle_camera_point_cloud_xyz"
          args="$(eval ('load depth_image_proc/point_cloud_xyz ' + manager) if use_nodelets else 'standalone depth_image_proc/point_cloud_xyz')">
      <remap from="image_rect" to="obstacle_camera/depth/image_raw"/>
      <remap from="points" to="obstacle_camera/depth/points"/>
    </node>
  </group>
</launch>
