<?xml version="1.0"?>
<!-- acrg-bench asset Soap_0; written by acrg-bench build-assets -->
<robot name="Soap_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0090" rpy="0 0 0"/>
      <mass value="0.2500"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_0_dish_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_0_dish.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0200 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0040 0.0030"/></geometry>
      <material name="Soap_0_m1"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0100 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0040 0.0030"/></geometry>
      <material name="Soap_0_m2"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0040 0.0030"/></geometry>
      <material name="Soap_0_m3"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0100 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0040 0.0030"/></geometry>
      <material name="Soap_0_m4"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0200 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0040 0.0030"/></geometry>
      <material name="Soap_0_m5"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_0_bar_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_0_m6"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
  </link>
</robot>
