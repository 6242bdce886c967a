<?xml version="1.0"?>
<!-- acrg-bench asset BathMat_0; written by acrg-bench build-assets -->
<robot name="BathMat_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0 0 0"/>
      <mass value="1.2000"/>
      <inertia ixx="0.0250" ixy="0" ixz="0" iyy="0.0640" iyz="0" izz="0.0890"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.5000 0.0120"/></geometry>
      <material name="BathMat_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.5000 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7400 0.0400 0.0010"/></geometry>
      <material name="BathMat_0_m1"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7400 0.0400 0.0010"/></geometry>
      <material name="BathMat_0_m2"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3500 0.0000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.4400 0.0010"/></geometry>
      <material name="BathMat_0_m3"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3500 0.0000 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.4400 0.0010"/></geometry>
      <material name="BathMat_0_m4"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
  </link>
</robot>
