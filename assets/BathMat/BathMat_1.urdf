<?xml version="1.0"?>
<!-- acrg-bench asset BathMat_1; written by acrg-bench build-assets -->
<robot name="BathMat_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0 0 0"/>
      <mass value="1.2000"/>
      <inertia ixx="0.0203" ixy="0" ixz="0" iyy="0.0563" iyz="0" izz="0.0765"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.4500 0.0120"/></geometry>
      <material name="BathMat_1_m0"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.4500 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/BathMat_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="BathMat_1_m1"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.2250" length="0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/BathMat_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="BathMat_1_m2"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.2250" length="0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.3700 0.0010"/></geometry>
      <material name="BathMat_1_m3"><color rgba="0.8130 0.6005 0.6005 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1500 0.0000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/BathMat_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="BathMat_1_m4"><color rgba="0.8130 0.6005 0.6005 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1500 0.0000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/BathMat_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="BathMat_1_m5"><color rgba="0.8130 0.6005 0.6005 1.0000"/></material>
    </visual>
  </link>
</robot>
