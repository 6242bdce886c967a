<?xml version="1.0"?>
<!-- acrg-bench asset FloorLamp_1; written by acrg-bench build-assets -->
<robot name="FloorLamp_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0577 1.3786" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="1.2098" ixy="0" ixz="0" iyy="1.2309" iyz="0" izz="0.2425"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1073 0.5042" rpy="0.0000 0.2637 -1.5708"/>
      <geometry><mesh filename="meshes/FloorLamp_1_v0.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m0"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1073 0.5042" rpy="0.0000 0.2637 -1.5708"/>
      <geometry><cylinder radius="0.0160" length="1.0358"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1429 -0.1402 0.5042" rpy="0.0000 0.2637 0.5236"/>
      <geometry><mesh filename="meshes/FloorLamp_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1429 -0.1402 0.5042" rpy="0.0000 0.2637 0.5236"/>
      <geometry><cylinder radius="0.0160" length="1.0358"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1429 -0.1402 0.5042" rpy="0.0000 0.2637 2.6180"/>
      <geometry><mesh filename="meshes/FloorLamp_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m2"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1429 -0.1402 0.5042" rpy="0.0000 0.2637 2.6180"/>
      <geometry><cylinder radius="0.0160" length="1.0358"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0577 1.0042" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0577 1.0042" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0577 1.2042" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0577 1.2042" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0110" length="0.3500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_1_shade.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_1_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_1_shade.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
