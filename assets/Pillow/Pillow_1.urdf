<?xml version="1.0"?>
<!-- acrg-bench asset Pillow_1; written by acrg-bench build-assets -->
<robot name="Pillow_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0195" ixy="0" ixz="0" iyy="0.0420" iyz="0" izz="0.0577"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_1_pillow.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_1_m0"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_1_pillow.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_1_hem.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_1_m1"><color rgba="0.7225 0.6885 0.6120 1.0000"/></material>
    </visual>
  </link>
</robot>
