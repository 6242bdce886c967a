<?xml version="1.0"?>
<!-- acrg-bench asset Pan_3; written by acrg-bench build-assets -->
<robot name="Pan_3">
  <link name="base">
    <inertial>
      <origin xyz="-0.1102 0.0000 0.0275" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0079" ixy="0" ixz="0" iyy="0.0229" iyz="0" izz="0.0301"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_body.obj" scale="1 1 1"/></geometry>
      <material name="Pan_3_m0"><color rgba="0.7000 0.4500 0.3000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1102 0.0000 0.0046" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_v1.obj" scale="1 1 1"/></geometry>
      <material name="Pan_3_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0598 0.0000 0.0457" rpy="0.0000 -0.1651 0.0000"/>
      <geometry><box size="0.0608 0.0180 0.0080"/></geometry>
      <material name="Pan_3_m2"><color rgba="0.7000 0.4500 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0278 -0.0060 0.0427" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="Pan_3_m3"><color rgba="0.7000 0.4500 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0278 0.0060 0.0427" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pan_3_m4"><color rgba="0.7000 0.4500 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1723 0.0000 0.0542" rpy="0.0000 -0.0514 0.0000"/>
      <geometry><box size="0.1752 0.0260 0.0160"/></geometry>
      <material name="Pan_3_m5"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_3_hole_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_3_m6"><color rgba="0.2750 0.1900 0.1100 1.0000"/></material>
    </visual>
  </link>
</robot>
