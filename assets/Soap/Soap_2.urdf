<?xml version="1.0"?>
<!-- acrg-bench asset Soap_2; written by acrg-bench build-assets -->
<robot name="Soap_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0032 0.0700" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_2_bottle_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_2_bottle.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_2_collar_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_2_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0068 0.1620" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0600 0.0200"/></geometry>
      <material name="Soap_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_2_label_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_2_m3"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
  </link>
</robot>
