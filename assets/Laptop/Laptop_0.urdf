<?xml version="1.0"?>
<!-- acrg-bench asset Laptop_0; written by acrg-bench build-assets -->
<robot name="Laptop_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0029 0.0387" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0178" ixy="0" ixz="0" iyy="0.0198" iyz="0" izz="0.0252"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0375 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.2300 0.0180"/></geometry>
      <material name="Laptop_0_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0375 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.2300 0.0180"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0145 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2900 0.0966 0.0010"/></geometry>
      <material name="Laptop_0_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0223 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0126 0.0012"/></geometry>
      <material name="Laptop_0_m2"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0039 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0126 0.0012"/></geometry>
      <material name="Laptop_0_m3"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0145 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0126 0.0012"/></geometry>
      <material name="Laptop_0_m4"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0329 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0126 0.0012"/></geometry>
      <material name="Laptop_0_m5"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0513 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0126 0.0012"/></geometry>
      <material name="Laptop_0_m6"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1065 0.0184" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0990 0.0552 0.0008"/></geometry>
      <material name="Laptop_0_m7"><color rgba="0.6480 0.6570 0.6750 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1116 0.1184" rpy="0.3491 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0070 0.2200"/></geometry>
      <material name="Laptop_0_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1116 0.1184" rpy="0.3491 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0070 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1092 0.1235" rpy="0.3491 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0010 0.1900"/></geometry>
      <material name="Laptop_0_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1154 0.1170" rpy="1.9199 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_0_m10"><color rgba="0.7900 0.7975 0.8125 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0735 0.0180" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_0_m11"><color rgba="0.5760 0.5840 0.6000 1.0000"/></material>
    </visual>
  </link>
</robot>
