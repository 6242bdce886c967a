<?xml version="1.0"?>
<!-- acrg-bench asset JewelleryBox_1; written by acrg-bench build-assets -->
<robot name="JewelleryBox_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0048 0.0655" rpy="0 0 0"/>
      <mass value="0.8000"/>
      <inertia ixx="0.0029" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0052"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0048 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.1500 0.1000"/></geometry>
      <material name="JewelleryBox_1_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0048 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.1500 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0048 0.1150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2240 0.1540 0.0300"/></geometry>
      <material name="JewelleryBox_1_m1"><color rgba="0.6940 0.3200 0.3030 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0048 0.1150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2240 0.1540 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0717 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.0030 0.0380"/></geometry>
      <material name="JewelleryBox_1_m2"><color rgba="0.5440 0.1700 0.1530 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0762 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_1_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0717 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.0030 0.0380"/></geometry>
      <material name="JewelleryBox_1_m4"><color rgba="0.5440 0.1700 0.1530 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0762 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_1_m5"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0048 0.1010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2250 0.1550 0.0020"/></geometry>
      <material name="JewelleryBox_1_m6"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
  </link>
</robot>
