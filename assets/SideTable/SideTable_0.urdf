<?xml version="1.0"?>
<!-- acrg-bench asset SideTable_0; written by acrg-bench build-assets -->
<robot name="SideTable_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3782" rpy="0 0 0"/>
      <mass value="8.0000"/>
      <inertia ixx="0.3367" ixy="0" ixz="0" iyy="0.3367" iyz="0" izz="0.2700"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/SideTable_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="SideTable_0_m0"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.4500 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1900 -0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
      <material name="SideTable_0_m1"><color rgba="0.7055 0.5865 0.4165 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1900 -0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1900 0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
      <material name="SideTable_0_m2"><color rgba="0.7055 0.5865 0.4165 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1900 0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 -0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
      <material name="SideTable_0_m3"><color rgba="0.7055 0.5865 0.4165 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 -0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
      <material name="SideTable_0_m4"><color rgba="0.7055 0.5865 0.4165 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 0.1900 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3500 0.3500 0.0200"/></geometry>
      <material name="SideTable_0_m5"><color rgba="0.7636 0.6348 0.4508 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3500 0.3500 0.0200"/></geometry>
    </collision>
  </link>
</robot>
