<?xml version="1.0"?>
<!-- acrg-bench asset Book_3; written by acrg-bench build-assets -->
<robot name="Book_3">
  <link name="base">
    <inertial>
      <origin xyz="-0.0017 0.0000 0.0180" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0027" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0039"/>
    </inertial>
    <visual>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1750 0.2500 0.0030"/></geometry>
      <material name="Book_3_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1750 0.2500 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0005 0.0000 0.0345" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1750 0.2500 0.0030"/></geometry>
      <material name="Book_3_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0345" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1750 0.2500 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0840 0.0000 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2500 0.0360"/></geometry>
      <material name="Book_3_m2"><color rgba="0.1870 0.1870 0.2040 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0840 0.0000 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2500 0.0360"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0015 0.0000 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1650 0.2420 0.0300"/></geometry>
      <material name="Book_3_m3"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0015 0.0000 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1650 0.2420 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0875 -0.0875 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0288"/></geometry>
      <material name="Book_3_m4"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0875 0.0875 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0288"/></geometry>
      <material name="Book_3_m5"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 0.0500 0.0365" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0963 0.0450 0.0010"/></geometry>
      <material name="Book_3_m6"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
  </link>
</robot>
