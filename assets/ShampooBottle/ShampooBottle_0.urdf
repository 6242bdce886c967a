<?xml version="1.0"?>
<!-- acrg-bench asset ShampooBottle_0; written by acrg-bench build-assets -->
<robot name="ShampooBottle_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0900" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_0_bottle_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_0_m0"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_0_bottle.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_0_cap_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_0_label_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
