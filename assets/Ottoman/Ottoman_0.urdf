<?xml version="1.0"?>
<!-- acrg-bench asset Ottoman_0; written by acrg-bench build-assets -->
<robot name="Ottoman_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2326" rpy="0 0 0"/>
      <mass value="9.0000"/>
      <inertia ixx="0.3337" ixy="0" ixz="0" iyy="0.3337" iyz="0" izz="0.3901"/>
    </inertial>
    <visual>
      <origin xyz="-0.2000 -0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2000 -0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0180" length="0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2000 0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_0_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2000 0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0180" length="0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2000 -0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_0_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2000 -0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0180" length="0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2000 0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_0_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2000 0.2000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0180" length="0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.5000 0.2700"/></geometry>
      <material name="Ottoman_0_m4"><color rgba="0.1980 0.4230 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.5000 0.2700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_top.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_0_m5"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_0_top.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.3365" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5060 0.5060 0.0070"/></geometry>
      <material name="Ottoman_0_m6"><color rgba="0.1540 0.3290 0.3430 1.0000"/></material>
    </visual>
  </link>
</robot>
