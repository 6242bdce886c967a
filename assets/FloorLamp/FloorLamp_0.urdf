<?xml version="1.0"?>
<!-- acrg-bench asset FloorLamp_0; written by acrg-bench build-assets -->
<robot name="FloorLamp_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 1.3856" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="1.2706" ixy="0" ixz="0" iyy="1.2706" iyz="0" izz="0.1470"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1500" length="0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.7550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0120" length="1.4500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_0_shade.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_0_m2"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_0_shade.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.6800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_0_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
