<?xml version="1.0"?>
<!-- acrg-bench asset Toilet_1; written by acrg-bench build-assets -->
<robot name="Toilet_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0815 0.3239" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="3.2432" ixy="0" ixz="0" iyy="2.4384" iyz="0" izz="1.6452"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_1_bowl.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_1_bowl.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_1_ring.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_1_m1"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_1_water.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_1_m2"><color rgba="0.7800 0.8400 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_1_lid.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_1_m3"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2550 0.5550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.1900 0.3500"/></geometry>
      <material name="Toilet_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2550 0.5550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.1900 0.3500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2500 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.2000 0.0300"/></geometry>
      <material name="Toilet_1_m5"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2500 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.2000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2500 0.4000"/></geometry>
      <material name="Toilet_1_m6"><color rgba="0.8924 0.8924 0.8730 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2500 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1450 -0.1525 0.6775" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0150 0.0150"/></geometry>
      <material name="Toilet_1_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
