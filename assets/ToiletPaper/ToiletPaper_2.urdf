<?xml version="1.0"?>
<!-- acrg-bench asset ToiletPaper_2; written by acrg-bench build-assets -->
<robot name="ToiletPaper_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0500" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0042"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll0_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll0_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m1"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll1_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m2"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll1_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m3"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll2_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m4"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll2.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll2_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m5"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll3_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m6"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll3.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToiletPaper_2_roll3_core_v.obj" scale="1 1 1"/></geometry>
      <material name="ToiletPaper_2_m7"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2240 0.0800 0.0020"/></geometry>
      <material name="ToiletPaper_2_m8"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1130 0.0000 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0800 0.0600"/></geometry>
      <material name="ToiletPaper_2_m9"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1130 0.0000 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0800 0.0600"/></geometry>
      <material name="ToiletPaper_2_m10"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
