<?xml version="1.0"?>
<!-- acrg-bench asset WaterGlass_0; written by acrg-bench build-assets -->
<robot name="WaterGlass_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0500" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_0_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_0_m0"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_0_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WaterGlass_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="WaterGlass_0_m1"><color rgba="0.5270 0.6120 0.6460 1.0000"/></material>
    </visual>
  </link>
</robot>
