<?xml version="1.0"?>
<!-- acrg-bench asset Fruit_2; written by acrg-bench build-assets -->
<robot name="Fruit_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0025 0.0075 0.0343" rpy="0 0 0"/>
      <mass value="0.5500"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0020"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit0_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m0"><color rgba="0.6800 0.1300 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0379 0.0176 0.0635" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit1_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m2"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0411 0.0296 0.0741" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m3"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit2_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m4"><color rgba="0.6400 0.7000 0.3000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_fruit2.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0051 -0.0344 0.0756" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_2_m5"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
