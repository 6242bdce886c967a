<?xml version="1.0"?>
<!-- acrg-bench asset BathMat_2; written by acrg-bench build-assets -->
<robot name="BathMat_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0 0 0"/>
      <mass value="1.2000"/>
      <inertia ixx="0.0303" ixy="0" ixz="0" iyy="0.0810" iyz="0" izz="0.1113"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.5500 0.0120"/></geometry>
      <material name="BathMat_2_m0"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.5500 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3600 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m1"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2700 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m2"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m3"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m4"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m5"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m6"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m7"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m8"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3600 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.5100 0.0020"/></geometry>
      <material name="BathMat_2_m9"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
  </link>
</robot>
