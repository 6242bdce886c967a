<?xml version="1.0"?>
<!-- acrg-bench asset ToothbrushCup_1; written by acrg-bench build-assets -->
<robot name="ToothbrushCup_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0107 0.0000 0.0525" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_1_cup_v.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_1_m0"><color rgba="0.7400 0.8500 0.8800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_1_cup.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0314 0.0000 0.1077" rpy="0.0000 -1.3508 0.0000"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_1_m1"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0500 0.0056 0.1809" rpy="0.0000 0.2200 0.0000"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_1_tube_v.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0466 0.0120 0.1729" rpy="0.0000 -0.3000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_1_m4"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
  </link>
</robot>
