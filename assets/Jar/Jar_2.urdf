<?xml version="1.0"?>
<!-- acrg-bench asset Jar_2; written by acrg-bench build-assets -->
<robot name="Jar_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0950" rpy="0 0 0"/>
      <mass value="0.7000"/>
      <inertia ixx="0.0032" ixy="0" ixz="0" iyy="0.0032" iyz="0" izz="0.0012"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_2_m0"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_2_contents_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_2_m1"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_2_cork_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_2_m2"><color rgba="0.6600 0.5000 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
