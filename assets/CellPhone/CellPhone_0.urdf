<?xml version="1.0"?>
<!-- acrg-bench asset CellPhone_0; written by acrg-bench build-assets -->
<robot name="CellPhone_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0 0 0"/>
      <mass value="0.2000"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.1500 0.0080"/></geometry>
      <material name="CellPhone_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.1500 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0350 0.0300 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0008 0.0220 0.0030"/></geometry>
      <material name="CellPhone_0_m1"><color rgba="0.0560 0.0560 0.0630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0083" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0640 0.1440 0.0006"/></geometry>
      <material name="CellPhone_0_m2"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0670 0.0088" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_0_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
