<?xml version="1.0"?>
<!-- acrg-bench asset ToiletPaper_1; written by acrg-bench build-assets -->
<robot name="ToiletPaper_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1000" rpy="0 0 0"/>
      <mass value="0.2400"/>
      <inertia ixx="0.0010" ixy="0" ixz="0" iyy="0.0010" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll0_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_1_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll0_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_1_m1"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll1_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_1_m2"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_1_roll1_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_1_m3"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
  </link>
</robot>
