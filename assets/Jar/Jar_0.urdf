<?xml version="1.0"?>
<!-- acrg-bench asset Jar_0; written by acrg-bench build-assets -->
<robot name="Jar_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0450" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_0_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_0_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_0_m1"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_0_label_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_0_m2"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_0_cloth_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
