<?xml version="1.0"?>
<!-- acrg-bench asset WallCabinet_1; written by acrg-bench build-assets -->
<robot name="WallCabinet_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0190 0.3600" rpy="0 0 0"/>
      <mass value="23.0000"/>
      <inertia ixx="1.2023" ixy="0" ixz="0" iyy="2.2203" iyz="0" izz="1.4354"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0190 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.2920 0.7200"/></geometry>
      <material name="WallCabinet_1_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0190 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.2920 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2000 0.1360 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3920 0.0180 0.7120"/></geometry>
      <material name="WallCabinet_1_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2000 0.1470 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0040 0.6000"/></geometry>
      <material name="WallCabinet_1_m2"><color rgba="0.7776 0.5832 0.3672 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 0.1550 0.0600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WallCabinet_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="WallCabinet_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.1360 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3920 0.0180 0.7120"/></geometry>
      <material name="WallCabinet_1_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.1470 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0040 0.6000"/></geometry>
      <material name="WallCabinet_1_m5"><color rgba="0.7776 0.5832 0.3672 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 0.1550 0.0600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WallCabinet_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="WallCabinet_1_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
