<?xml version="1.0"?>
<!-- acrg-bench asset Rug_2; written by acrg-bench build-assets -->
<robot name="Rug_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0 0 0"/>
      <mass value="12.2400"/>
      <inertia ixx="2.9478" ixy="0" ixz="0" iyy="5.8752" iyz="0" izz="8.8230"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.4000 1.7000 0.0050"/></geometry>
      <material name="Rug_2_m0"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.4000 1.7000 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.7400 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.3000 0.1200 0.0010"/></geometry>
      <material name="Rug_2_m1"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.7400 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.3000 0.1200 0.0010"/></geometry>
      <material name="Rug_2_m2"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-1.0900 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 1.3600 0.0010"/></geometry>
      <material name="Rug_2_m3"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="1.0900 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 1.3600 0.0010"/></geometry>
      <material name="Rug_2_m4"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Rug_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Rug_2_m5"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0065" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Rug_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="Rug_2_m6"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6200 0.0000 0.0055" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.2400 0.2400 0.0010"/></geometry>
      <material name="Rug_2_m7"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6200 0.0000 0.0055" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.2400 0.2400 0.0010"/></geometry>
      <material name="Rug_2_m8"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
  </link>
</robot>
