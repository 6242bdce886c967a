<?xml version="1.0"?>
<!-- acrg-bench asset KnifeBlock_2; written by acrg-bench build-assets -->
<robot name="KnifeBlock_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1000" rpy="0 0 0"/>
      <mass value="1.8000"/>
      <inertia ixx="0.0165" ixy="0" ixz="0" iyy="0.0165" iyz="0" izz="0.0040"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_2_m1"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_2_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_2_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0255 0.0150 0.2547" rpy="0.0000 0.1000 0.0000"/>
      <geometry><box size="0.0200 0.0160 0.1100"/></geometry>
      <material name="KnifeBlock_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0290 0.0100 0.2498" rpy="0.0000 -0.0800 0.0000"/>
      <geometry><box size="0.0200 0.0160 0.1000"/></geometry>
      <material name="KnifeBlock_2_m4"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0022 -0.0280 0.2449" rpy="0.0000 0.0500 0.0000"/>
      <geometry><box size="0.0200 0.0160 0.0900"/></geometry>
      <material name="KnifeBlock_2_m5"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0328 -0.0180 0.2397" rpy="0.0000 0.1200 0.0000"/>
      <geometry><box size="0.0200 0.0160 0.0800"/></geometry>
      <material name="KnifeBlock_2_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0260 -0.0200 0.2496" rpy="0.0000 -0.1200 0.0000"/>
      <geometry><box size="0.0200 0.0160 0.1000"/></geometry>
      <material name="KnifeBlock_2_m7"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
