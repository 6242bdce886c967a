<?xml version="1.0"?>
<!-- acrg-bench asset Clothes_0; written by acrg-bench build-assets -->
<robot name="Clothes_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0027 0.0000 0.0486" rpy="0 0 0"/>
      <mass value="1.0500"/>
      <inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0085" iyz="0" izz="0.0122"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment0.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment1.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_0_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment2.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_0_m2"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_0_garment2.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
