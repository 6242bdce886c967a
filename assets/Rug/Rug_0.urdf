<?xml version="1.0"?>
<!-- acrg-bench asset Rug_0; written by acrg-bench build-assets -->
<robot name="Rug_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0 0 0"/>
      <mass value="8.4000"/>
      <inertia ixx="1.3720" ixy="0" ixz="0" iyy="2.8000" iyz="0" izz="4.1720"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.0000 1.4000 0.0050"/></geometry>
      <material name="Rug_0_m0"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.0000 1.4000 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.6000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8800 0.0800 0.0010"/></geometry>
      <material name="Rug_0_m1"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.6000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8800 0.0800 0.0010"/></geometry>
      <material name="Rug_0_m2"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.9000 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 1.1200 0.0010"/></geometry>
      <material name="Rug_0_m3"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.9000 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 1.1200 0.0010"/></geometry>
      <material name="Rug_0_m4"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.4850 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0300 0.0010"/></geometry>
      <material name="Rug_0_m5"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.4850 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0300 0.0010"/></geometry>
      <material name="Rug_0_m6"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7850 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.9400 0.0010"/></geometry>
      <material name="Rug_0_m7"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7850 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.9400 0.0010"/></geometry>
      <material name="Rug_0_m8"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0055" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.6400 0.6400 0.0010"/></geometry>
      <material name="Rug_0_m9"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0065" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.3600 0.3600 0.0010"/></geometry>
      <material name="Rug_0_m10"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
  </link>
</robot>
