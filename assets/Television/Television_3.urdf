<?xml version="1.0"?>
<!-- acrg-bench asset Television_3; written by acrg-bench build-assets -->
<robot name="Television_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0105 0.3291" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.4420" ixy="0" ixz="0" iyy="1.2308" iyz="0" izz="0.9040"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.3400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9200 0.0700 0.5600"/></geometry>
      <material name="Television_3_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.3400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9200 0.0700 0.5600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0360 0.3490" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8960 0.0020 0.5180"/></geometry>
      <material name="Television_3_m1"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0355 0.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0010 0.0060"/></geometry>
      <material name="Television_3_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0600 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5520 0.0500 0.2800"/></geometry>
      <material name="Television_3_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0600 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5520 0.0500 0.2800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3400 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
      <material name="Television_3_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3400 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3400 0.0500 0.0560" rpy="0.0000 -0.7217 -1.5708"/>
      <geometry><box size="0.1332 0.0350 0.0120"/></geometry>
      <material name="Television_3_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3400 -0.0500 0.0560" rpy="0.0000 -0.7217 1.5708"/>
      <geometry><box size="0.1332 0.0350 0.0120"/></geometry>
      <material name="Television_3_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3400 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
      <material name="Television_3_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3400 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3400 0.0500 0.0560" rpy="0.0000 -0.7217 -1.5708"/>
      <geometry><box size="0.1332 0.0350 0.0120"/></geometry>
      <material name="Television_3_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3400 -0.0500 0.0560" rpy="0.0000 -0.7217 1.5708"/>
      <geometry><box size="0.1332 0.0350 0.0120"/></geometry>
      <material name="Television_3_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
