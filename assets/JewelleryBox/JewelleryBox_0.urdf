<?xml version="1.0"?>
<!-- acrg-bench asset JewelleryBox_0; written by acrg-bench build-assets -->
<robot name="JewelleryBox_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0015 0.0458" rpy="0 0 0"/>
      <mass value="0.6000"/>
      <inertia ixx="0.0013" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.0030"/>
    </inertial>
    <visual>
      <origin xyz="-0.0850 -0.0515 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_0_m0"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0850 -0.0515 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0850 0.0485 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_0_m1"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0850 0.0485 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0850 -0.0515 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_0_m2"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0850 -0.0515 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0850 0.0485 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_0_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0850 0.0485 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0015 0.0330" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1300 0.0500"/></geometry>
      <material name="JewelleryBox_0_m4"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0015 0.0330" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1300 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0015 0.0705" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2040 0.1340 0.0250"/></geometry>
      <material name="JewelleryBox_0_m5"><color rgba="0.4640 0.3680 0.2960 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0015 0.0705" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2040 0.1340 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0015 0.0835" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.0900 0.0010"/></geometry>
      <material name="JewelleryBox_0_m6"><color rgba="0.2640 0.1680 0.0960 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0665 0.0580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0040 0.0220"/></geometry>
      <material name="JewelleryBox_0_m7"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
  </link>
</robot>
