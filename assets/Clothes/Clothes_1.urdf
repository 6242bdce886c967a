<?xml version="1.0"?>
<!-- acrg-bench asset Clothes_1; written by acrg-bench build-assets -->
<robot name="Clothes_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0065 0.0000 0.0584" rpy="0 0 0"/>
      <mass value="0.7000"/>
      <inertia ixx="0.0048" ixy="0" ixz="0" iyy="0.0073" iyz="0" izz="0.0106"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_1_garment0.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_1_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_1_garment0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_1_garment1.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_1_m1"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_1_garment1.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
