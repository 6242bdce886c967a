<?xml version="1.0"?>
<!-- acrg-bench asset GarbageCan_0; written by acrg-bench build-assets -->
<robot name="GarbageCan_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0162 0.2114" rpy="0 0 0"/>
      <mass value="2.0000"/>
      <inertia ixx="0.0517" ixy="0" ixz="0" iyy="0.0457" iyz="0" izz="0.0343"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0162 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0162 0.0125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1440" length="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0162 0.2125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_0_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0162 0.2125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1400" length="0.3750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_0_lid.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_0_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_0_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_0_rim.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_0_m3"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1438 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.0600 0.0150"/></geometry>
      <material name="GarbageCan_0_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1613 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0250 0.0300"/></geometry>
      <material name="GarbageCan_0_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
