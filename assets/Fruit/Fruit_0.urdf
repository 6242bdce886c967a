<?xml version="1.0"?>
<!-- acrg-bench asset Fruit_0; written by acrg-bench build-assets -->
<robot name="Fruit_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0375" rpy="0 0 0"/>
      <mass value="1.6000"/>
      <inertia ixx="0.0103" ixy="0" ixz="0" iyy="0.0103" iyz="0" izz="0.0180"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_bowl_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m0"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_bowl.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m1"><color rgba="0.4400 0.3040 0.1760 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_fruit0_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m2"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m3"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_fruit1_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m4"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0620 0.0200 0.0982" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m5"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_fruit2_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m6"><color rgba="0.6800 0.1300 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0530 0.0350 0.0880" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m7"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_fruit3_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m8"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0200 -0.0650 0.0983" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m9"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_fruit4_v.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m10"><color rgba="0.6400 0.7000 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0420 -0.0500 0.0890" rpy="0.0000 0.2187 0.0000"/>
      <geometry><mesh filename="meshes/Fruit_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Fruit_0_m11"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
