<?xml version="1.0"?>
<!-- acrg-bench asset Pot_1; written by acrg-bench build-assets -->
<robot name="Pot_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0600" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0120" ixy="0" ixz="0" iyy="0.0161" iyz="0" izz="0.0202"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m1"><color rgba="0.5440 0.1700 0.1530 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_lidrim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m3"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1720" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Pot_1_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1325 0.0000 0.0975" rpy="0.0000 -0.1107 3.1416"/>
      <geometry><box size="0.0453 0.0600 0.0140"/></geometry>
      <material name="Pot_1_m6"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1325 0.0000 0.0975" rpy="0.0000 -0.1107 0.0000"/>
      <geometry><box size="0.0453 0.0600 0.0140"/></geometry>
      <material name="Pot_1_m7"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
  </link>
</robot>
