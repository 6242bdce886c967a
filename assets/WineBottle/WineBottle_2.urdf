<?xml version="1.0"?>
<!-- acrg-bench asset WineBottle_2; written by acrg-bench build-assets -->
<robot name="WineBottle_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1725" rpy="0 0 0"/>
      <mass value="1.3000"/>
      <inertia ixx="0.0139" ixy="0" ixz="0" iyy="0.0139" iyz="0" izz="0.0009"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_2_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_2_m0"><color rgba="0.5200 0.3000 0.1000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_2_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_2_label_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_2_m1"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_2_label_top_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_2_m2"><color rgba="0.6600 0.5000 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/WineBottle_2_cork_v.obj" scale="1 1 1"/></geometry>
      <material name="WineBottle_2_m3"><color rgba="0.6600 0.5000 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
