<!-- Evaluator: records estimates against the motion-capture ground truth. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="estimates" default="[encoder:odom]"/>
  <arg name="output_dir" default=""/>
  <arg name="prefix" default="run"/>
  <arg name="json" default=""/>
  <arg name="metadata_json" default="{}"/>
  <node pkg="nodelet" type="nodelet" name="evaluator" args="load wheelchair_nav/evaluator $(arg manager)" output="screen">
    <rosparam param="estimates" subst_value="true">$(arg estimates)</rosparam>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="prefix" value="$(arg prefix)"/>
    <param name="json_path" value="$(arg json)"/>
    <param name="metadata_json" value="$(arg metadata_json)"/>
  </node>
</launch>
