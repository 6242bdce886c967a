<?xml version="1.0"?>
<!-- acrg-bench asset Pan_1; written by acrg-bench build-assets -->
<robot name="Pan_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.1052 0.0000 0.0250" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0069" ixy="0" ixz="0" iyy="0.0204" iyz="0" izz="0.0266"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_body.obj" scale="1 1 1"/></geometry>
      <material name="Pan_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1052 0.0000 0.0046" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="Pan_1_m1"><color rgba="0.6120 0.6205 0.6375 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0548 0.0000 0.0415" rpy="0.0000 -0.1651 0.0000"/>
      <geometry><box size="0.0608 0.0180 0.0080"/></geometry>
      <material name="Pan_1_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0228 -0.0060 0.0385" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Pan_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0228 0.0060 0.0385" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pan_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1623 0.0000 0.0500" rpy="0.0000 -0.0545 0.0000"/>
      <geometry><box size="0.1652 0.0260 0.0160"/></geometry>
      <material name="Pan_1_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_1_hole_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_1_m6"><color rgba="0.3600 0.3650 0.3750 1.0000"/></material>
    </visual>
  </link>
</robot>
