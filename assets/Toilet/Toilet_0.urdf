<?xml version="1.0"?>
<!-- acrg-bench asset Toilet_0; written by acrg-bench build-assets -->
<robot name="Toilet_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0817 0.3346" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="2.7005" ixy="0" ixz="0" iyy="1.9247" iyz="0" izz="1.5363"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_bowl.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_bowl.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_ring.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_water.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_0_m2"><color rgba="0.7800 0.8400 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_lid.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2450 0.5650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.1900 0.3700"/></geometry>
      <material name="Toilet_0_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2450 0.5650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.1900 0.3700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2400 0.7650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3900 0.2000 0.0300"/></geometry>
      <material name="Toilet_0_m5"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2400 0.7650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3900 0.2000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2300 0.4000"/></geometry>
      <material name="Toilet_0_m6"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2300 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2450 0.7830" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_0_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
