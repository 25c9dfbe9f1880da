<!-- The drive watchdog between the controller and the drive: the drive gets `cmd_vel` while it
     is fresh and zero after `timeout` (config/drive_watchdog.yaml) of silence. Always a process
     of its own (nodelet standalone), never in the stack's manager: a crash of that manager stops
     the controller's commands, and the watchdog then sends zero. A real drive connects to
     `drive/cmd_vel` (docs/ros_workflow.md, "A real wheelchair"). -->
<launch>
  <arg name="config" default="$(find wheelchair_nav)/config/drive_watchdog.yaml"/>
  <arg name="input" default="cmd_vel" doc="the controller's command"/>
  <arg name="output" default="drive/cmd_vel" doc="what the drive obeys"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile: its accelerations ramp the drive back up after a zero"/>
  <node pkg="nodelet" type="nodelet" name="drive_watchdog" args="standalone wheelchair_nav/drive_watchdog" output="screen" respawn="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <remap from="cmd_vel" to="$(arg input)"/>
    <remap from="drive/cmd_vel" to="$(arg output)"/>
  </node>
</launch>
