<?xml version="1.0"?>
<!-- The power wheelchair for rviz (visual only, fixed joints): base_link on the floor midway
     between the drive wheels, x forward. The camera frames are not here: the simulator (or
     your calibration) publishes base_link -> <camera>_link, which may differ from nominal. -->
<robot name="wheelchair">
  <material name="frame"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="seat"><color rgba="0.15 0.2 0.45 1"/></material>
  <material name="tyre"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="arm"><color rgba="0.75 0.75 0.78 1"/></material>

  <link name="base_link"/>

  <link name="chassis">
    <visual><origin xyz="0.05 0 0.25"/><geometry><box size="0.80 0.50 0.14"/></geometry><material name="frame"/></visual>
  </link>
  <joint name="chassis_joint" type="fixed"><parent link="base_link"/><child link="chassis"/></joint>

  <link name="seat">
    <visual><origin xyz="0.0 0 0.50"/><geometry><box size="0.46 0.46 0.10"/></geometry><material name="seat"/></visual>
    <visual><origin xyz="-0.22 0 0.80"/><geometry><box size="0.08 0.46 0.52"/></geometry><material name="seat"/></visual>
  </link>
  <joint name="seat_joint" type="fixed"><parent link="base_link"/><child link="seat"/></joint>

  <!-- Drive wheels: radius 0.17 m, track 0.56 m (config/platform_paper.yaml, nominal). -->
  <link name="left_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.17" length="0.06"/></geometry><material name="tyre"/></visual>
  </link>
  <joint name="left_wheel_joint" type="fixed"><parent link="base_link"/><child link="left_wheel"/><origin xyz="0 0.28 0.17"/></joint>
  <link name="right_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.17" length="0.06"/></geometry><material name="tyre"/></visual>
  </link>
  <joint name="right_wheel_joint" type="fixed"><parent link="base_link"/><child link="right_wheel"/><origin xyz="0 -0.28 0.17"/></joint>

  <!-- Swivel casters, front and back (mid-wheel drive). -->
  <link name="casters">
    <visual><origin xyz="0.38 0.20 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="tyre"/></visual>
    <visual><origin xyz="0.38 -0.20 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="tyre"/></visual>
    <visual><origin xyz="-0.30 0.20 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="tyre"/></visual>
    <visual><origin xyz="-0.30 -0.20 0.06" rpy="1.5708 0 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="tyre"/></visual>
  </link>
  <joint name="casters_joint" type="fixed"><parent link="base_link"/><child link="casters"/></joint>

  <!-- The robot arm on the right armrest (stowed), and the camera mast. -->
  <link name="arm">
    <visual><origin xyz="0.10 -0.30 0.70"/><geometry><cylinder radius="0.04" length="0.40"/></geometry><material name="arm"/></visual>
    <visual><origin xyz="0.25 -0.30 0.90" rpy="0 1.5708 0"/><geometry><cylinder radius="0.035" length="0.30"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="arm_joint" type="fixed"><parent link="base_link"/><child link="arm"/></joint>
  <link name="mast">
    <visual><origin xyz="0.30 0 0.80"/><geometry><box size="0.03 0.03 0.60"/></geometry><material name="frame"/></visual>
  </link>
  <joint name="mast_joint" type="fixed"><parent link="base_link"/><child link="mast"/></joint>
</robot>
