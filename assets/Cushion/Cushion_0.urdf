<?xml version="1.0"?>
<!-- acrg-bench asset Cushion_0; written by acrg-bench build-assets -->
<robot name="Cushion_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0750" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0094" ixy="0" ixz="0" iyy="0.0094" iyz="0" izz="0.0169"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_0_cushion.obj" scale="1 1 1"/></geometry>
      <material name="Cushion_0_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_0_cushion.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
