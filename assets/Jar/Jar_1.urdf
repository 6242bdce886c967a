<?xml version="1.0"?>
<!-- acrg-bench asset Jar_1; written by acrg-bench build-assets -->
<robot name="Jar_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0845" rpy="0 0 0"/>
      <mass value="0.8000"/>
      <inertia ixx="0.0033" ixy="0" ixz="0" iyy="0.0033" iyz="0" izz="0.0022"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_1_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_knob_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_1_m2"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Jar_1_band_v.obj" scale="1 1 1"/></geometry>
      <material name="Jar_1_m3"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
  </link>
</robot>
