<?xml version="1.0"?>
<!-- acrg-bench asset Bowl_1; written by acrg-bench build-assets -->
<robot name="Bowl_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0325" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0020"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_1_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_1_glaze_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_1_m1"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_1_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_1_m2"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
