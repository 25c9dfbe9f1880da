<!-- One square-loop experiment (paper V-A), headless: simulator, encoder odometry, optionally
     the ICP odometry and EKF correction, the controller on the chosen pose source, the
     evaluator, and the square driver, which ends the launch.
     scheme: encoder (control on odom, paper IV-A) | fused (control on map, IV-B)
     fused: also run ICP + EKF and evaluate the ICP-updated estimate (default: with scheme fused
            or mode offline/online given explicitly by the bench script)
     mode: online (real time, frames dropped when late) | offline (lockstep: every frame registered)
     save_calibration: the EKF's learned encoder calibration saved into calibration_output
            (default: the chair profile) by the square driver at the end, before the evaluator
            finishes (bench selfcal) -->
<launch>
  <arg name="loops" default="1"/>
  <arg name="side" default="2.0"/>
  <arg name="direction" default="ccw"/>
  <arg name="seed" default="1"/>
  <arg name="world" default="$(find wheelchair_nav)/worlds/mocap_lab.yaml"/>
  <arg name="platform_file" default="$(find wheelchair_nav)/config/platform_paper.yaml" doc="the simulated truth (what the floor does)"/>
  <arg name="chair" default="$(find wheelchair_nav)/config/chairs/paper.yaml" doc="the chair profile (config/chairs/NAME.yaml): what the software is told about the chair"/>
  <arg name="scheme" default="encoder"/>
  <arg name="fused" default="$(eval scheme == 'fused')"/>
  <arg name="mode" default="online"/>
  <arg name="calibration" default="$(find wheelchair_nav)/config/covariances_calibrated.yaml"/>
  <arg name="icp_calibrated" default="$(find wheelchair_nav)/config/icp_calibrated.yaml"/>
  <arg name="icp_method" default="" doc="empty: from the ICP parameter files"/>
  <arg name="icp_target" default="" doc="empty: from the ICP parameter files"/>
  <arg name="rate" default="$(eval 5 if not fused else (1.0 if mode == 'online' else 3.0))"
       doc="real-time factor; online ICP needs 1.0"/>
  <arg name="output_dir" default=""/>
  <arg name="prefix" default="square"/>
  <arg name="json" default=""/>
  <arg name="manager" default="wheelchair_nav_manager"/>
  <arg name="calibrate_to" default="" doc="also run the covariance calibrator and write its YAML here"/>
  <arg name="record" default="" doc="also record the run into this bag (launch/record.launch)"/>
  <arg name="faults" default="[]" doc="the simulator's injected faults (bench faults)"/>
  <arg name="diagnostics_bag" default="" doc="also record /diagnostics, /rosout_agg and the fusion verdicts into this bag (bench faults)"/>
  <arg name="encoder_counter_bits" default="32"/>
  <arg name="encoder_initial_ticks" default="0"/>
  <arg name="save_calibration" default="false" doc="with fused: at the end the square driver asks the EKF to save its learned encoder calibration (ekf_correction/save_calibration, before evaluator/finish; the run fails when it has not converged)"/>
  <arg name="calibration_output" default="" doc="where the EKF saves it; empty: into the chair profile itself"/>
  <arg name="obstacle_points" default="" doc="the controller's obstacle stop on this cloud (e.g. obstacle_camera/depth/points; needs cameras)"/>
  <arg name="sim_manager" default="$(arg manager)" doc="the simulator's manager; another name runs the simulated chair apart from the stack (crash_manager_at)"/>
  <arg name="crash_manager_at" default="-1" doc="sim s at which the stack's manager is killed (bench faults manager_crash; needs sim_manager apart); the launch ends crash_watch_s later"/>
  <arg name="crash_watch_s" default="5.0"/>
  <arg name="crash_report" default="" doc="where the crash's time is written (JSON)"/>
  <arg name="end_at" default="-1" doc="sim s at which the run ends, loop done or not (a bench faults row that needs only the fault and what follows it; no figures then)"/>
  <!-- The drivers' clocks (s; default exact stamps; launch/sim.launch says what each does) -->
  <arg name="camera_latency" default="0"/>
  <arg name="camera_jitter" default="0"/>
  <arg name="camera_drop_probability" default="0"/>
  <arg name="camera_late_probability" default="0"/>
  <arg name="camera_late_delay" default="0.1"/>
  <arg name="encoder_jitter" default="0"/>
  <arg name="clock_offset" default="0"/>
  <arg name="pose_frame" value="$(eval 'map' if scheme == 'fused' else 'odom')"/>

  <node if="$(eval sim_manager != manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

  <include file="$(find wheelchair_nav)/launch/sim.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg sim_manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="platform_file" value="$(arg platform_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="cameras" value="$(eval fused or obstacle_points != '')"/>
    <arg name="lockstep" value="$(eval fused and mode == 'offline')"/>
    <arg name="lockstep_topics" value="[ekf_correction/fusion]"/>
    <!-- offline: every frame registered, however loaded the machine is -->
    <arg name="lockstep_timeout" value="10.0"/>
    <arg name="faults" value="$(arg faults)"/>
    <arg name="encoder_counter_bits" value="$(arg encoder_counter_bits)"/>
    <arg name="encoder_initial_ticks" value="$(arg encoder_initial_ticks)"/>
    <arg name="camera_latency" value="$(arg camera_latency)"/>
    <arg name="camera_jitter" value="$(arg camera_jitter)"/>
    <arg name="camera_drop_probability" value="$(arg camera_drop_probability)"/>
    <arg name="camera_late_probability" value="$(arg camera_late_probability)"/>
    <arg name="camera_late_delay" value="$(arg camera_late_delay)"/>
    <arg name="encoder_jitter" value="$(arg encoder_jitter)"/>
    <arg name="clock_offset" value="$(arg clock_offset)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/encoder_odometry.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="counter_bits" value="$(arg encoder_counter_bits)"/>
  </include>
  <group if="$(arg fused)">
    <include file="$(find wheelchair_nav)/launch/icp_odometry.launch">
      <arg name="manager" value="$(arg manager)"/>
      <arg name="calibrated" value="$(arg icp_calibrated)"/>
      <arg name="method" value="$(arg icp_method)"/>
      <arg name="target" value="$(arg icp_target)"/>
    </include>
    <include file="$(find wheelchair_nav)/launch/ekf_correction.launch">
      <arg name="chair" value="$(arg chair)"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="calibration" value="$(arg calibration)"/>
      <arg name="calibration_output" value="$(arg calibration_output)"/>
    </include>
  </group>
  <include file="$(find wheelchair_nav)/launch/base_controller.launch">
    <arg name="chair" value="$(arg chair)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="pose_frame" value="$(arg pose_frame)"/>
    <arg name="obstacle_points" value="$(arg obstacle_points)"/>
  </include>
  <include file="$(find wheelchair_nav)/launch/evaluator.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="estimates" value="$(eval '[encoder:odom, fused:odom_corrected]' if fused else '[encoder:odom]')"/>
    <arg name="stats" value="$(arg fused)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="prefix" value="$(arg prefix)"/>
    <arg name="json" value="$(arg json)"/>
    <arg name="metadata_json" value="{&quot;loops&quot;: $(arg loops), &quot;seed&quot;: $(arg seed), &quot;direction&quot;: &quot;$(arg direction)&quot;, &quot;side_m&quot;: $(arg side), &quot;scheme&quot;: &quot;$(arg scheme)&quot;, &quot;mode&quot;: &quot;$(arg mode)&quot;, &quot;rate&quot;: $(arg rate)}"/>
  </include>

  <node if="$(eval calibrate_to != '')" pkg="nodelet" type="nodelet" name="covariance_calibrator"
        args="load wheelchair_nav/covariance_calibrator $(arg manager)" output="screen">
    <param name="output_file" value="$(arg calibrate_to)"/>
  </node>

  <include if="$(eval record != '')" file="$(find wheelchair_nav)/launch/record.launch">
    <arg name="bag" value="$(arg record)"/>
  </include>

  <node if="$(eval diagnostics_bag != '')" pkg="rosbag" type="record" name="diagnostics_recorder"
        args="-O $(arg diagnostics_bag) /diagnostics /rosout_agg ekf_correction/fusion /controller_state /drive/cmd_vel /ground_truth" output="log"/>

  <node if="$(eval float(crash_manager_at) >= 0)" pkg="wheelchair_nav" type="crash_node.py" name="crash_node" required="true" output="screen">
    <param name="node" value="/$(arg manager)"/>
    <param name="at" value="$(arg crash_manager_at)"/>
    <param name="watch_s" value="$(arg crash_watch_s)"/>
    <param name="report" value="$(arg crash_report)"/>
  </node>
  <node if="$(eval float(end_at) >= 0)" pkg="wheelchair_nav" type="crash_node.py" name="run_end" required="true" output="screen">
    <param name="node" value=""/>
    <param name="at" value="$(arg end_at)"/>
    <param name="watch_s" value="0.0"/>
  </node>

  <node pkg="wheelchair_nav" type="square_driver" name="square_driver" required="true" output="screen">
    <rosparam param="finish_services" subst_value="true">$(eval '[' + ('ekf_correction/save_calibration, ' if save_calibration and fused else '') + 'evaluator/finish' + (', covariance_calibrator/finish' if calibrate_to != '' else '') + ']')</rosparam>
    <param name="loops" value="$(arg loops)"/>
    <param name="side" value="$(arg side)"/>
    <param name="direction" value="$(arg direction)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
  </node>
</launch>
