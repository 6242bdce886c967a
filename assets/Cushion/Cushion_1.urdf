<?xml version="1.0"?>
<!-- acrg-bench asset Cushion_1; written by acrg-bench build-assets -->
<robot name="Cushion_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0600" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0035" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0120"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_1_cushion.obj" scale="1 1 1"/></geometry>
      <material name="Cushion_1_m0"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_1_cushion.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_1_piping.obj" scale="1 1 1"/></geometry>
      <material name="Cushion_1_m1"><color rgba="0.5600 0.4480 0.1960 1.0000"/></material>
    </visual>
  </link>
</robot>
