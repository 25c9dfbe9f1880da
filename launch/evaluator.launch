<!-- Evaluator: records estimates against the motion-capture ground truth. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="use_nodelets" default="true" doc="false: each nodelet in a process of its own (nodelet standalone)"/>
  <arg name="estimates" default="[encoder:odom]"/>
  <arg name="output_dir" default=""/>
  <arg name="prefix" default="run"/>
  <arg name="json" default=""/>
  <arg name="metadata_json" default="{}"/>
  <arg name="stats" default="false" doc="record the ICP pipeline's statistics"/>
  <arg name="finish_on_shutdown" default="false" doc="evaluate and write the files when unloaded (unless ~finish ran)"/>
  <node pkg="nodelet" type="nodelet" name="evaluator" args="$(eval ('load wheelchair_nav/evaluator ' + manager) if use_nodelets else 'standalone wheelchair_nav/evaluator')" output="screen">
    <rosparam param="estimates" subst_value="true">$(arg estimates)</rosparam>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="prefix" value="$(arg prefix)"/>
    <param name="json_path" value="$(arg json)"/>
    <param name="metadata_json" value="$(arg metadata_json)"/>
    <param name="finish_on_shutdown" value="$(arg finish_on_shutdown)"/>
    <param if="$(arg stats)" name="cloud_topic" value="odom_camera/depth/points"/>
    <param if="$(arg stats)" name="icp_increment_topic" value="icp_odometry/increment"/>
    <param if="$(arg stats)" name="fusion_topic" value="ekf_correction/fusion"/>
  </node>
</launch>
