<?xml version="1.0"?>
<!-- acrg-bench asset Television_1; written by acrg-bench build-assets -->
<robot name="Television_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.4320" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.6976" ixy="0" ixz="0" iyy="2.2025" iyz="0" izz="1.6201"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2500 0.0450 0.7300"/></geometry>
      <material name="Television_1_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2500 0.0450 0.7300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0235 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2260 0.0020 0.7060"/></geometry>
      <material name="Television_1_m1"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0230 0.0760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0010 0.0060"/></geometry>
      <material name="Television_1_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5050 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
      <material name="Television_1_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5050 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5050 0.0500 0.0610" rpy="0.0000 -0.7753 -1.5708"/>
      <geometry><box size="0.1400 0.0350 0.0120"/></geometry>
      <material name="Television_1_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5050 -0.0500 0.0610" rpy="0.0000 -0.7753 1.5708"/>
      <geometry><box size="0.1400 0.0350 0.0120"/></geometry>
      <material name="Television_1_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5050 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
      <material name="Television_1_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5050 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.2400 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5050 0.0500 0.0610" rpy="0.0000 -0.7753 -1.5708"/>
      <geometry><box size="0.1400 0.0350 0.0120"/></geometry>
      <material name="Television_1_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5050 -0.0500 0.0610" rpy="0.0000 -0.7753 1.5708"/>
      <geometry><box size="0.1400 0.0350 0.0120"/></geometry>
      <material name="Television_1_m8"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
