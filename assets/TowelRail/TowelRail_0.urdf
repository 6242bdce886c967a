<?xml version="1.0"?>
<!-- acrg-bench asset TowelRail_0; written by acrg-bench build-assets -->
<robot name="TowelRail_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0122 0.0270" rpy="0 0 0"/>
      <mass value="1.6000"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0507" iyz="0" izz="0.0513"/>
    </inertial>
    <visual>
      <origin xyz="-0.2800 -0.0395 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m0"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2800 -0.0395 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0270" length="0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2800 -0.0070 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m1"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2800 -0.0070 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0090" length="0.0750"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2800 0.0305 0.0270" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m2"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2800 -0.0395 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2800 -0.0395 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0270" length="0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2800 -0.0070 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2800 -0.0070 0.0270" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0090" length="0.0750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2800 0.0305 0.0270" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0305 0.0270" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_0_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0305 0.0270" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0095" length="0.6000"/></geometry>
    </collision>
  </link>
</robot>
