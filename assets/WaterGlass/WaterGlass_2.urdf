<?xml version="1.0"?>
<!-- acrg-bench asset WaterGlass_2; written by acrg-bench build-assets -->
<robot name="WaterGlass_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0825" rpy="0 0 0"/>
      <mass value="0.2500"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_2_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_2_m0"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_2_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_2_m1"><color rgba="0.5610 0.6630 0.7310 1.0000"/></material>
    </visual>
  </link>
</robot>
