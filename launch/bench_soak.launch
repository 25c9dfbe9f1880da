<!-- The soak (issue 6, `./wheelchair bench soak`): the whole stack (wheelchair_nav.launch: the
     simulator, encoder odometry, ICP + EKF, OctoMap mapper, planner, controller, paths) drives
     square loops in the lab for a long time, ICP-updated scheme, online. The controller's
     obstacle stop is off: the loops pass furniture closer than its stop distance. The bench
     script samples every process's memory, the ICP's rate and its latency. -->
<launch>
  <arg name="loops" default="36" doc="about 50 s of sim time each"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="seed" default="1"/>
  <arg name="rate" default="1.0"/>
  <arg name="use_nodelets" default="true" doc="false: every nodelet in a process of its own (memory per nodelet)"/>
  <include file="$(find wheelchair_nav)/launch/wheelchair_nav.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="world" value="$(find wheelchair_nav)/worlds/mocap_lab.yaml"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="obstacle_stop" value="false"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
  </include>
  <node pkg="wheelchair_nav" type="square_driver" name="square_driver" required="true" output="screen">
    <rosparam param="finish_services">[]</rosparam>
    <param name="loops" value="$(arg loops)"/>
    <param name="pose_frame" value="map"/>
    <param name="timeout" value="100000"/>
  </node>
</launch>
