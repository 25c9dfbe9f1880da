<!-- One Kinect v1 through Debian's libfreenect (wheelchair_nav/kinect_driver): publishes
     <camera>/depth/image_raw and <camera>/depth/camera_info and the <camera>_link ->
     <camera>_depth_optical_frame transform, for depth_clouds.launch to make the clouds. Real
     hardware only: the simulator publishes the same topics, so never together with sim.launch
     (wheelchair_nav.launch sim:=false kinect:=true includes this once per Kinect).
     fakenect:=DIR replays a recording (fakenect-record, or scripts' write_fakenect_dump) instead
     of the device; the manager this starts then loads fakenect's libfreenect. -->
<launch>
  <arg name="camera" default="odom_camera" doc="the chair profile's camera name: the topics' namespace and the frames' prefix"/>
  <arg name="device_index" default="0" doc="libfreenect's device index (0: the first Kinect found on USB)"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile: camera must be one of its cameras (its mount is the camera link)"/>
  <arg name="manager" default="$(arg camera)_kinect_manager"/>
  <arg name="start_manager" default="true" doc="false: load into a running manager (wheelchair_nav.launch's)"/>
  <arg name="depth_format" default="mm" doc="mm: the device's own millimetres | 11bit: raw disparity converted here (fakenect needs it)"/>
  <arg name="encoding" default="16UC1" doc="16UC1 (mm) | 32FC1 (m)"/>
  <arg name="camera_info_url" default="" doc="a camera_calibration YAML file; empty: the factory Kinect v1 depth intrinsics"/>
  <arg name="fakenect" default="" doc="a fakenect recording directory to replay instead of the device (needs start_manager)"/>
  <arg name="fakenect_lib_dir" default="/usr/lib/x86_64-linux-gnu/fakenect" doc="where Debian's libfreenect-dev puts fakenect's libfreenect"/>

  <!-- No bond heartbeat timeout: on a starved CPU a loader that misses heartbeats would unload its
       nodelet mid-run (the odometry gone under a seated user); loaders still unload theirs on exit. -->
  <param name="/bond_disable_heartbeat_timeout" value="true"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <env if="$(eval fakenect != '')" name="FAKENECT_PATH" value="$(arg fakenect)"/>
    <env if="$(eval fakenect != '')" name="LD_LIBRARY_PATH" value="$(arg fakenect_lib_dir):$(optenv LD_LIBRARY_PATH)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="$(arg camera)_driver" args="load wheelchair_nav/kinect_driver $(arg manager)" output="screen">
    <param name="camera" value="$(arg camera)"/>
    <param name="device_index" value="$(arg device_index)"/>
    <param name="chair_file" value="$(arg chair)"/>
    <param name="depth_format" value="$(eval '11bit' if fakenect != '' else depth_format)"/>
    <param name="encoding" value="$(arg encoding)"/>
    <param name="camera_info_url" value="$(arg camera_info_url)"/>
  </node>
</launch>
