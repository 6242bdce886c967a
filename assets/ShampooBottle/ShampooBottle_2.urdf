<?xml version="1.0"?>
<!-- acrg-bench asset ShampooBottle_2; written by acrg-bench build-assets -->
<robot name="ShampooBottle_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0030 0.0950" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0027" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_2_bottle_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_2_bottle.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_2_collar_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_2_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0030 0.2150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0120 0.2320" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0550 0.0160"/></geometry>
      <material name="ShampooBottle_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_2_label_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_2_m4"><color rgba="0.4400 0.4400 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
