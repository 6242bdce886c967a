<?xml version="1.0"?>
<!-- acrg-bench asset Desk_1; written by acrg-bench build-assets -->
<robot name="Desk_1">
  <link name="base">
    <inertial>
      <origin xyz="0.3377 -0.0216 0.4104" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="2.6313" ixy="0" ixz="0" iyy="6.3062" iyz="0" izz="6.1250"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.7000 0.0300"/></geometry>
      <material name="Desk_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.7000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4850 -0.0150 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.6500 0.7200"/></geometry>
      <material name="Desk_1_m1"><color rgba="0.7820 0.7820 0.7650 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4850 -0.0150 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.6500 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6750 -0.0050 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.6700 0.7200"/></geometry>
      <material name="Desk_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6750 -0.0050 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.6700 0.7200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1900 -0.3300 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9400 0.0200 0.3700"/></geometry>
      <material name="Desk_1_m3"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1900 -0.3300 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9400 0.0200 0.3700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4850 0.3190 0.6033" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4020 0.0180 0.2253"/></geometry>
      <material name="Desk_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4850 0.3445 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1845 0.0110 0.0110"/></geometry>
      <material name="Desk_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4078 0.3335 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5623 0.3335 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4850 0.3190 0.3700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4020 0.0180 0.2253"/></geometry>
      <material name="Desk_1_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4850 0.3445 0.4167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1845 0.0110 0.0110"/></geometry>
      <material name="Desk_1_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4078 0.3335 0.4167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5623 0.3335 0.4167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m11"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4850 0.3190 0.1367" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4020 0.0180 0.2253"/></geometry>
      <material name="Desk_1_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4850 0.3445 0.1833" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1845 0.0110 0.0110"/></geometry>
      <material name="Desk_1_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4078 0.3335 0.1833" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5623 0.3335 0.1833" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Desk_1_m15"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
