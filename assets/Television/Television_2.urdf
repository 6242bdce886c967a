<?xml version="1.0"?>
<!-- acrg-bench asset Television_2; written by acrg-bench build-assets -->
<robot name="Television_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0092 0.3940" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.6005" ixy="0" ixz="0" iyy="1.7576" iyz="0" izz="1.2629"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0100 0.4150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0600 0.6500"/></geometry>
      <material name="Television_2_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0100 0.4150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0600 0.6500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0410 0.4150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0760 0.0020 0.6260"/></geometry>
      <material name="Television_2_m1"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0405 0.0960" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0010 0.0060"/></geometry>
      <material name="Television_2_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2300 0.0150"/></geometry>
      <material name="Television_2_m3"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2300 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0300 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.2400"/></geometry>
      <material name="Television_2_m4"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0300 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.2400"/></geometry>
    </collision>
  </link>
</robot>
