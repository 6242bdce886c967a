<?xml version="1.0"?>
<!-- acrg-bench asset Shoes_1; written by acrg-bench build-assets -->
<robot name="Shoes_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0362" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0067" ixy="0" ixz="0" iyy="0.0044" iyz="0" izz="0.0102"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe0_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe0_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe0_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe0_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe0_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe2_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe2_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe2_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m4"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe2_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_1_shoe2_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_1_m5"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
