<?xml version="1.0"?>
<!-- acrg-bench asset Plate_0; written by acrg-bench build-assets -->
<robot name="Plate_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0110" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0023" ixy="0" ixz="0" iyy="0.0023" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_0_plate_v.obj" scale="1 1 1"/></geometry>
      <material name="Plate_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Plate_0_plate.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
