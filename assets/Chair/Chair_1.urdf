<?xml version="1.0"?>
<!-- acrg-bench asset Chair_1; written by acrg-bench build-assets -->
<robot name="Chair_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0637 0.5154" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.4524" ixy="0" ixz="0" iyy="0.4338" iyz="0" izz="0.1949"/>
    </inertial>
    <visual>
      <origin xyz="-0.1950 -0.1570 0.1906" rpy="0.0000 0.0372 -2.3562"/>
      <geometry><mesh filename="meshes/Chair_1_v0.obj" scale="1 1 1"/></geometry>
      <material name="Chair_1_m0"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1950 -0.1570 0.1906" rpy="0.0000 0.0372 -2.3562"/>
      <geometry><cylinder radius="0.0160" length="0.3803"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1950 0.2130 0.1906" rpy="0.0000 0.0372 2.3562"/>
      <geometry><mesh filename="meshes/Chair_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="Chair_1_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1950 0.2130 0.1906" rpy="0.0000 0.0372 2.3562"/>
      <geometry><cylinder radius="0.0160" length="0.3803"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1950 -0.1570 0.1906" rpy="0.0000 0.0372 -0.7854"/>
      <geometry><mesh filename="meshes/Chair_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="Chair_1_m2"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1950 -0.1570 0.1906" rpy="0.0000 0.0372 -0.7854"/>
      <geometry><cylinder radius="0.0160" length="0.3803"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1950 0.2130 0.1906" rpy="0.0000 0.0372 0.7854"/>
      <geometry><mesh filename="meshes/Chair_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Chair_1_m3"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1950 0.2130 0.1906" rpy="0.0000 0.0372 0.7854"/>
      <geometry><cylinder radius="0.0160" length="0.3803"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0280 0.3606" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.4300 0.0400"/></geometry>
      <material name="Chair_1_m4"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0280 0.4206" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4500 0.0800"/></geometry>
      <material name="Chair_1_m5"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0280 0.4206" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4500 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0280 0.4626" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.4300 0.0080"/></geometry>
      <material name="Chair_1_m6"><color rgba="0.4240 0.5500 0.4240 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1951 0.6739" rpy="0.1200 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0600 0.4700"/></geometry>
      <material name="Chair_1_m7"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1951 0.6739" rpy="0.1200 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0600 0.4700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1653 0.6775" rpy="0.1200 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0050 0.4100"/></geometry>
      <material name="Chair_1_m8"><color rgba="0.4240 0.5500 0.4240 1.0000"/></material>
    </visual>
  </link>
</robot>
