<?xml version="1.0"?>
<!-- acrg-bench asset WaterGlass_1; written by acrg-bench build-assets -->
<robot name="WaterGlass_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0725" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_1_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_1_m0"><color rgba="0.7400 0.8500 0.8800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_1_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_1_m1"><color rgba="0.6290 0.7225 0.7480 1.0000"/></material>
    </visual>
  </link>
</robot>
