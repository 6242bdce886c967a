<?xml version="1.0"?>
<!-- acrg-bench asset Desk_0; written by acrg-bench build-assets -->
<robot name="Desk_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0423 0.6340" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="2.3062" ixy="0" ixz="0" iyy="5.0062" iyz="0" izz="4.5000"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Desk_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="Desk_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.6000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5600 -0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
      <material name="Desk_0_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5600 -0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5600 0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
      <material name="Desk_0_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5600 0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5600 -0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
      <material name="Desk_0_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5600 -0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5600 0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
      <material name="Desk_0_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5600 0.2600 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2700 0.5950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Desk_0_t5.obj" scale="1 1 1"/></geometry>
      <material name="Desk_0_m5"><color rgba="0.6480 0.4860 0.3060 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2700 0.5950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0700 0.0200 0.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2490 0.6800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Desk_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="Desk_0_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2680 0.6800" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Desk_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="Desk_0_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0100 0.6800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.5000 0.0800"/></geometry>
      <material name="Desk_0_m8"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
  </link>
</robot>
