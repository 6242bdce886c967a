<?xml version="1.0"?>
<!-- acrg-bench asset DeskLamp_0; written by acrg-bench build-assets -->
<robot name="DeskLamp_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0663 0.0147" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0347" ixy="0" ixz="0" iyy="0.0246" iyz="0" izz="0.0165"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0652 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0652 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0800" length="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0852 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0852 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0140" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0652 0.0265" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m2"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 -0.0252 0.0280" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0080 0.0060"/></geometry>
      <material name="DeskLamp_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1202 0.1825" rpy="0.0000 0.2895 -1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0602 0.3500" rpy="0.0000 1.0863 1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1552 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 -0.1202 0.1825" rpy="0.0000 0.2895 -1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_shade_v.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0848 0.3475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_0_m9"><color rgba="1.0000 0.9300 0.7000 1.0000"/></material>
    </visual>
  </link>
</robot>
