<?xml version="1.0"?>
<!-- acrg-bench asset WineBottle_1; written by acrg-bench build-assets -->
<robot name="WineBottle_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0 0 0"/>
      <mass value="1.3000"/>
      <inertia ixx="0.0106" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_1_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_1_m0"><color rgba="0.4400 0.4400 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_1_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_1_label_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_1_m1"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_1_label_top_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_1_m2"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_1_foil_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_1_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
  </link>
</robot>
