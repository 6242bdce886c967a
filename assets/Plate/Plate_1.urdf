<?xml version="1.0"?>
<!-- acrg-bench asset Plate_1; written by acrg-bench build-assets -->
<robot name="Plate_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.0019" iyz="0" izz="0.0038"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_1_plate_v.obj" scale="1 1 1"/></geometry>
      <material name="Plate_1_m0"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_1_plate.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_1_band_v.obj" scale="1 1 1"/></geometry>
      <material name="Plate_1_m1"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
  </link>
</robot>
