<?xml version="1.0"?>
<!-- acrg-bench asset TowelRail_1; written by acrg-bench build-assets -->
<robot name="TowelRail_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0126 0.0300" rpy="0 0 0"/>
      <mass value="2.2000"/>
      <inertia ixx="0.0031" ixy="0" ixz="0" iyy="0.0796" iyz="0" izz="0.0813"/>
    </inertial>
    <visual>
      <origin xyz="-0.3000 -0.0525 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0100 0.0600"/></geometry>
      <material name="TowelRail_1_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3000 -0.0525 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0100 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3000 0.0050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1050 0.0120"/></geometry>
      <material name="TowelRail_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3000 0.0050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1050 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3000 -0.0525 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0100 0.0600"/></geometry>
      <material name="TowelRail_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3000 -0.0525 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0100 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3000 0.0050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1050 0.0120"/></geometry>
      <material name="TowelRail_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3000 0.0050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1050 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0025 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0025 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3250 -0.0025 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m5"><color rgba="0.0880 0.0880 0.0960 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3250 -0.0025 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m6"><color rgba="0.0880 0.0880 0.0960 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0475 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0475 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3250 0.0475 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m8"><color rgba="0.0880 0.0880 0.0960 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3250 0.0475 0.0300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_1_v9.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_1_m9"><color rgba="0.0880 0.0880 0.0960 1.0000"/></material>
    </visual>
  </link>
</robot>
