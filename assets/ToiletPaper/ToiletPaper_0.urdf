<?xml version="1.0"?>
<!-- acrg-bench asset ToiletPaper_0; written by acrg-bench build-assets -->
<robot name="ToiletPaper_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0005 0.0500" rpy="0 0 0"/>
      <mass value="0.1200"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_0_roll_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_0_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_0_roll.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_0_roll_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_0_m1"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0545 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.1000"/></geometry>
      <material name="ToiletPaper_0_m2"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
  </link>
</robot>
