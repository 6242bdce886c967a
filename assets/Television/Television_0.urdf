<?xml version="1.0"?>
<!-- acrg-bench asset Television_0; written by acrg-bench build-assets -->
<robot name="Television_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0090 0.3616" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.5153" ixy="0" ixz="0" iyy="1.4624" iyz="0" izz="1.0529"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0100 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0500 0.6000"/></geometry>
      <material name="Television_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0100 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0500 0.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0360 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9760 0.0020 0.5760"/></geometry>
      <material name="Television_0_m1"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0355 0.0860" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0010 0.0060"/></geometry>
      <material name="Television_0_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.2300 0.0150"/></geometry>
      <material name="Television_0_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.2300 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0250 0.1150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0300 0.2300"/></geometry>
      <material name="Television_0_m4"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0250 0.1150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0300 0.2300"/></geometry>
    </collision>
  </link>
</robot>
