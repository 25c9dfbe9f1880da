<?xml version="1.0"?>
<package format="3">
  <name>wheelchair_nav</name>
  <version>0.1.0</version>
  <description>
    Localization and motion control for an uncalibrated power wheelchair from wheel encoders
    and Kinect-class depth cameras: encoder odometry (arc model), ICP odometry fused by an EKF,
    OctoMap obstacle mapping and A*/OMPL planning, with a simulator and motion-capture ground
    truth to measure every claim (Mashali et al., "Design, Implementation and Evaluation of a
    Motion Control Scheme for Mobile Platforms with High Uncertainties").
  </description>
  <maintainer email="dev@wheelchair-nav.local">wheelchair_nav developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- setup.py: the Python library src/wheelchair_nav (catkin_python_setup). -->
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <!-- The ROS packages here are CMakeLists.txt's ROS_COMPONENTS, which catkin_package() exports
       as CATKIN_DEPENDS: each must stay a run dependency here (catkin refuses one that is not).
       The rest: what src/, include/ and the launch files include or start. -->
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>topic_tools</depend>
  <depend>rosbag</depend>
  <depend>tf2_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>message_filters</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>roslib</depend>
  <depend>eigen</depend>
  <depend>boost</depend>
  <depend>yaml-cpp</depend>
  <depend>libpcl-all-dev</depend>
  <depend>pcl_conversions</depend>
  <depend>libopencv-dev</depend>
  <depend>octomap</depend>
  <depend>ompl</depend>
  <!-- The Kinect v1 driver (src/sensors/kinect, src/ros/sensors/kinect_driver_nodelet.cpp): libfreenect; its fakenect replays recordings in the
       kinect_fakenect rostest (both in Debian's libfreenect0.5, which libfreenect-dev pulls in). -->
  <depend>libfreenect-dev</depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- Launch files: rviz.launch (robot_state_publisher, rviz); the benchmark scripts start
       experiments with `roslaunch` (src/wheelchair_nav/launch.py). -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- Python scripts: rospy (bench_soak.py), numpy and matplotlib (plot_trajectories.py,
       plot_avoid.py), yaml (chair_urdf.py, run by rviz.launch; bench_selfcal.py). -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <!-- roslaunch_add_file_check in CMakeLists.txt; `rosrun` in the Python rostests (rosbash);
       genpy.dynamic in self_calibration_test.py; PIL's ImageGrab and Xvfb in rviz_screenshot_test.py. -->
  <test_depend>roslaunch</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>genpy</test_depend>
  <test_depend>python3-pil</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
