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
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libpcl-all-dev</depend>
  <depend>pcl_conversions</depend>
  <depend>libopencv-dev</depend>
  <depend>octomap</depend>
  <depend>ompl</depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>depth_image_proc</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
