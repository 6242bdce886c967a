<?xml version="1.0"?>
<!-- acrg-bench asset Pot_0; written by acrg-bench build-assets -->
<robot name="Pot_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0750" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0123" ixy="0" ixz="0" iyy="0.0162" iyz="0" izz="0.0176"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m1"><color rgba="0.6120 0.6205 0.6375 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_lidrim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1880" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.2020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_handle0_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_0_handle2_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_0_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
