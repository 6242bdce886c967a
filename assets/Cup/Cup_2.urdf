<?xml version="1.0"?>
<!-- acrg-bench asset Cup_2; written by acrg-bench build-assets -->
<robot name="Cup_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0202 0.0000 0.0561" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0010" iyz="0" izz="0.0008"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_2_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_2_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_2_m1"><color rgba="0.3840 0.1200 0.1080 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_2_foot_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_2_m2"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_2_handle_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_2_m3"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
  </link>
</robot>
