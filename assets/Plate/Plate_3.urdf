<?xml version="1.0"?>
<!-- acrg-bench asset Plate_3; written by acrg-bench build-assets -->
<robot name="Plate_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_3_plate_v.obj" scale="1 1 1"/></geometry>
      <material name="Plate_3_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_3_plate.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_3_band_v.obj" scale="1 1 1"/></geometry>
      <material name="Plate_3_m1"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
