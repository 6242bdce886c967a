<?xml version="1.0"?>
<!-- acrg-bench asset Cup_0; written by acrg-bench build-assets -->
<robot name="Cup_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0167 0.0000 0.0475" rpy="0 0 0"/>
      <mass value="0.3500"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0167 0.0000 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="Cup_0_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_0_band_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_0_m2"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cup_0_handle_v.obj" scale="1 1 1"/></geometry>
      <material name="Cup_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
