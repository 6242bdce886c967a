<?xml version="1.0"?>
<!-- acrg-bench asset Toilet_2; written by acrg-bench build-assets -->
<robot name="Toilet_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0836 0.3400" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="2.8960" ixy="0" ixz="0" iyy="2.0623" iyz="0" izz="1.7582"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_bowl.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_2_m0"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_bowl.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_ring.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_2_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_water.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_2_m2"><color rgba="0.7800 0.8400 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_lid.obj" scale="1 1 1"/></geometry>
      <material name="Toilet_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toilet_2_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2650 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.1900 0.3900"/></geometry>
      <material name="Toilet_2_m4"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2650 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.1900 0.3900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2600 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4300 0.2000 0.0300"/></geometry>
      <material name="Toilet_2_m5"><color rgba="0.8633 0.8148 0.6984 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2600 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4300 0.2000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2700 0.4000"/></geometry>
      <material name="Toilet_2_m6"><color rgba="0.8633 0.8148 0.6984 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1750 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2700 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1550 -0.1625 0.7175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0150 0.0150"/></geometry>
      <material name="Toilet_2_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
