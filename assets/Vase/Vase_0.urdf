<?xml version="1.0"?>
<!-- acrg-bench asset Vase_0; written by acrg-bench build-assets -->
<robot name="Vase_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1475" rpy="0 0 0"/>
      <mass value="1.3000"/>
      <inertia ixx="0.0130" ixy="0" ixz="0" iyy="0.0130" iyz="0" izz="0.0068"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Vase_0_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_0_lip_v.obj" scale="1 1 1"/></geometry>
      <material name="Vase_0_m1"><color rgba="0.1820 0.2520 0.3850 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_0_band_v.obj" scale="1 1 1"/></geometry>
      <material name="Vase_0_m2"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
  </link>
</robot>
