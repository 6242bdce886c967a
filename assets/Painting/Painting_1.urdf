<?xml version="1.0"?>
<!-- acrg-bench asset Painting_1; written by acrg-bench build-assets -->
<robot name="Painting_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0044 0.3000" rpy="0 0 0"/>
      <mass value="3.6200"/>
      <inertia ixx="0.1089" ixy="0" ixz="0" iyy="0.3530" iyz="0" izz="0.2446"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0300 0.0500"/></geometry>
      <material name="Painting_1_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0300 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0300 0.0500"/></geometry>
      <material name="Painting_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.0300 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4250 0.0000 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.5000"/></geometry>
      <material name="Painting_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4250 0.0000 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4250 0.0000 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.5000"/></geometry>
      <material name="Painting_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4250 0.0000 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0150 0.5000"/></geometry>
      <material name="Painting_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 0.3000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0150 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0438 0.0015 0.2525" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Painting_1_m5"><color rgba="0.8500 0.5500 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1466 0.0025 0.2119" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2530 0.0010 0.1805"/></geometry>
      <material name="Painting_1_m6"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1355 0.0035 0.3046" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="Painting_1_m7"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1344 0.0045 0.3699" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1227 0.0010 0.1063"/></geometry>
      <material name="Painting_1_m8"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
  </link>
</robot>
