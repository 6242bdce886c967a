<?xml version="1.0"?>
<!-- acrg-bench asset Laptop_2; written by acrg-bench build-assets -->
<robot name="Laptop_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0032 0.0351" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0157" ixy="0" ixz="0" iyy="0.0161" iyz="0" izz="0.0221"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0421 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.2100 0.0180"/></geometry>
      <material name="Laptop_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0421 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.2100 0.0180"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0211 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0882 0.0010"/></geometry>
      <material name="Laptop_2_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0125 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0115 0.0012"/></geometry>
      <material name="Laptop_2_m2"><color rgba="0.3300 0.3360 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0043 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0115 0.0012"/></geometry>
      <material name="Laptop_2_m3"><color rgba="0.3300 0.3360 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0211 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0115 0.0012"/></geometry>
      <material name="Laptop_2_m4"><color rgba="0.3300 0.3360 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0379 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0115 0.0012"/></geometry>
      <material name="Laptop_2_m5"><color rgba="0.3300 0.3360 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0547 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0115 0.0012"/></geometry>
      <material name="Laptop_2_m6"><color rgba="0.3300 0.3360 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1051 0.0184" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0504 0.0008"/></geometry>
      <material name="Laptop_2_m7"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1017 0.1056" rpy="0.4363 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0070 0.2000"/></geometry>
      <material name="Laptop_2_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1017 0.1056" rpy="0.4363 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0070 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0997 0.1109" rpy="0.4363 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0010 0.1700"/></geometry>
      <material name="Laptop_2_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1053 0.1039" rpy="2.0071 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_2_m10"><color rgba="0.9400 0.9400 0.9250 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0589 0.0180" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_2_m11"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
  </link>
</robot>
