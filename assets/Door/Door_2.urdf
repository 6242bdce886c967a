<?xml version="1.0"?>
<!-- acrg-bench asset Door_2; written by acrg-bench build-assets -->
<robot name="Door_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0096 1.0636" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="9.3708" ixy="0" ixz="0" iyy="11.6167" iyz="0" izz="2.2608"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 1.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0400 2.0500"/></geometry>
      <material name="Door_2_m0"><color rgba="0.5500 0.6000 0.6200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 1.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0400 2.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4850 -0.0075 1.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1200"/></geometry>
      <material name="Door_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4850 -0.0075 1.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4850 -0.0075 1.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1200"/></geometry>
      <material name="Door_2_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4850 -0.0075 1.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 2.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0450 0.0700"/></geometry>
      <material name="Door_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 2.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0450 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0120 1.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.0040 0.8000"/></geometry>
      <material name="Door_2_m4"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0120 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.0040 0.7000"/></geometry>
      <material name="Door_2_m5"><color rgba="0.4950 0.5400 0.5580 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3800 0.0140 1.0000" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="Door_2_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3800 0.0240 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0120 0.0240"/></geometry>
      <material name="Door_2_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3200 0.0260 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0080 0.0200"/></geometry>
      <material name="Door_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3800 0.0120 0.9300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="Door_2_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
