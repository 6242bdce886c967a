<?xml version="1.0"?>
<!-- acrg-bench asset Fruit_1; written by acrg-bench build-assets -->
<robot name="Fruit_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0375" rpy="0 0 0"/>
      <mass value="1.4000"/>
      <inertia ixx="0.0077" ixy="0" ixz="0" iyy="0.0077" iyz="0" izz="0.0123"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_bowl_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_bowl.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m1"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_fruit0_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m2"><color rgba="0.6400 0.7000 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0020 0.0000 0.0958" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m3"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_fruit1_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m4"><color rgba="0.6400 0.7000 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0520 0.0300 0.1035" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m5"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_fruit2_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m6"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0480 0.0300 0.1056" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m7"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_fruit3_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m8"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0550 0.0924" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_1_v9.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_1_m9"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
  </link>
</robot>
