<?xml version="1.0"?>
<!-- acrg-bench asset JewelleryBox_2; written by acrg-bench build-assets -->
<robot name="JewelleryBox_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0345" rpy="0 0 0"/>
      <mass value="0.3500"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0009"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_pot_v.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_2_m1"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_knob_v.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_2_m2"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/JewelleryBox_2_trim_v.obj" scale="1 1 1"/></geometry>
      <material name="JewelleryBox_2_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
  </link>
</robot>
