<?xml version="1.0"?>
<!-- acrg-bench asset StoveBurner_2; written by acrg-bench build-assets -->
<robot name="StoveBurner_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0040"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1100" length="0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_2_outline_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_2_m1"><color rgba="0.7750 0.7800 0.7850 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_2_inner_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_2_m2"><color rgba="0.6400 0.6480 0.6560 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0900 0.0152" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.0020 0.0008"/></geometry>
      <material name="StoveBurner_2_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0900 0.0152" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0120 0.0008"/></geometry>
      <material name="StoveBurner_2_m4"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
