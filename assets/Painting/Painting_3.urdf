<?xml version="1.0"?>
<!-- acrg-bench asset Painting_3; written by acrg-bench build-assets -->
<robot name="Painting_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0043 0.3500" rpy="0 0 0"/>
      <mass value="4.1000"/>
      <inertia ixx="0.1677" ixy="0" ixz="0" iyy="0.5091" iyz="0" izz="0.3420"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0300 0.0600"/></geometry>
      <material name="Painting_3_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0300 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0300 0.0600"/></geometry>
      <material name="Painting_3_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0300 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4700 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0300 0.5800"/></geometry>
      <material name="Painting_3_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4700 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0300 0.5800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4700 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0300 0.5800"/></geometry>
      <material name="Painting_3_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4700 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0300 0.5800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0150 0.5800"/></geometry>
      <material name="Painting_3_m4"><color rgba="0.7800 0.8400 0.8600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0150 0.5800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1100 0.0015 0.3150" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_3_v5.obj" scale="1 1 1"/></geometry>
      <material name="Painting_3_m5"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2007 0.0025 0.2665" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2667 0.0010 0.2426"/></geometry>
      <material name="Painting_3_m6"><color rgba="0.8500 0.5500 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1665 0.0035 0.4281" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_3_v7.obj" scale="1 1 1"/></geometry>
      <material name="Painting_3_m7"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1326 0.0045 0.2694" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2112 0.0010 0.1857"/></geometry>
      <material name="Painting_3_m8"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
  </link>
</robot>
