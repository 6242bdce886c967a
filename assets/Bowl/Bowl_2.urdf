<?xml version="1.0"?>
<!-- acrg-bench asset Bowl_2; written by acrg-bench build-assets -->
<robot name="Bowl_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0425" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0010"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_2_m0"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_2_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_2_m1"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
  </link>
</robot>
