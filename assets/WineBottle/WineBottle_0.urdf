<?xml version="1.0"?>
<!-- acrg-bench asset WineBottle_0; written by acrg-bench build-assets -->
<robot name="WineBottle_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1510" rpy="0 0 0"/>
      <mass value="1.3000"/>
      <inertia ixx="0.0106" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0012"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_0_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_0_m0"><color rgba="0.1100 0.2500 0.1500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_0_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_0_label_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_0_m1"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_0_label_top_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_0_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_0_foil_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_0_m3"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
  </link>
</robot>
