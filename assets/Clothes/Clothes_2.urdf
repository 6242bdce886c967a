<?xml version="1.0"?>
<!-- acrg-bench asset Clothes_2; written by acrg-bench build-assets -->
<robot name="Clothes_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0708" rpy="0 0 0"/>
      <mass value="1.7500"/>
      <inertia ixx="0.0090" ixy="0" ixz="0" iyy="0.0132" iyz="0" izz="0.0163"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment0_v.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_2_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment1_v.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_2_m1"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment2_v.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_2_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment2.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment3_v.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_2_m3"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment3.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment4_v.obj" scale="1 1 1"/></geometry>
      <material name="Clothes_2_m4"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Clothes_2_garment4.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
