<?xml version="1.0"?>
<!-- acrg-bench asset DeskLamp_1; written by acrg-bench build-assets -->
<robot name="DeskLamp_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0664 0.0167" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0341" ixy="0" ixz="0" iyy="0.0264" iyz="0" izz="0.0149"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0656 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v0.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0656 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0850" length="0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0856 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m1"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0856 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0140" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0656 0.0315" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m2"><color rgba="0.6150 0.6290 0.6500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 -0.0256 0.0330" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0080 0.0060"/></geometry>
      <material name="DeskLamp_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0756 0.2150" rpy="0.0000 0.0689 1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m4"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0406 0.3900" rpy="0.0000 0.6947 1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m5"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0244 0.4200" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m6"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0656 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m7"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0156 0.4200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m8"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_shade_v.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m9"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0716 0.3725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_1_m10"><color rgba="1.0000 0.9300 0.7000 1.0000"/></material>
    </visual>
  </link>
</robot>
