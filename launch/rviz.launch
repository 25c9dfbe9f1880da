<!-- What rviz shows (rviz/wheelchair_nav.rviz): the wheelchair model (generated from
     the chair profile, through robot_state_publisher), the truth, encoder-only and ICP-updated trajectories as paths
     (trajectory_paths nodelet: trajectory/truth, trajectory/encoder, trajectory/fused), the
     clouds, the OctoMap voxels, both grids and the planned path. 2D Nav Goal sends goals. -->
<launch>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="rviz" default="true" doc="false: only the model and the paths (rviz runs elsewhere)"/>
  <arg name="config" default="$(find wheelchair_nav)/rviz/wheelchair_nav.rviz"/>
  <arg name="use_nodelets" default="true" doc="false: the paths node runs standalone"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair (the model is generated from it)"/>
  <!-- The model from the chair profile (scripts/chair_urdf.py: its wheels, its Kinect mounts). -->
  <param name="robot_description" command="/usr/bin/python3 $(find wheelchair_nav)/scripts/chair_urdf.py $(arg chair)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="nodelet" type="nodelet" name="trajectory_paths" output="screen"
        args="$(eval ('load wheelchair_nav/trajectory_paths ' + manager) if use_nodelets else 'standalone wheelchair_nav/trajectory_paths')"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)"/>
</launch>
