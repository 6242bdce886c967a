<?xml version="1.0"?>
<!-- acrg-bench asset Cup_1; written by acrg-bench build-assets -->
<robot name="Cup_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0232" rpy="0 0 0"/>
      <mass value="0.3500"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0013"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_saucer_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_1_m0"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_saucer.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_1_m1"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_1_m2"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Cup_1_m3"><color rgba="0.5200 0.3000 0.1000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_1_handle_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_1_m4"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
  </link>
</robot>
