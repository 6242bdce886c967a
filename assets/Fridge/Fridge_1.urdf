<?xml version="1.0"?>
<!-- acrg-bench asset Fridge_1; written by acrg-bench build-assets -->
<robot name="Fridge_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0244 0.9280" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="20.2690" ixy="0" ixz="0" iyy="20.1477" iyz="0" izz="5.7463"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0480 0.9250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_1_t0.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0480 0.9250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.6700 1.8500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2830 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6900 0.0100 0.0700"/></geometry>
      <material name="Fridge_1_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1770 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0590 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m4"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0590 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1770 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2900 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_1_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3120 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_1_t8.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_1_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3120 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7460 0.0500 0.5440"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3120 1.2450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_1_t9.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_1_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3120 1.2450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7460 0.0500 1.2040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3120 0.6400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.0520 0.0060"/></geometry>
      <material name="Fridge_1_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.3720 1.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.7000"/></geometry>
      <material name="Fridge_1_m11"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.3520 0.7100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_1_m12"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.3520 1.3700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_1_m13"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3720 0.5700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.0200 0.0200"/></geometry>
      <material name="Fridge_1_m14"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2050 0.3520 0.5700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0300 0.0150"/></geometry>
      <material name="Fridge_1_m15"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2050 0.3520 0.5700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0300 0.0150"/></geometry>
      <material name="Fridge_1_m16"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3730 1.8560" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7100 0.0040 0.0120"/></geometry>
      <material name="Fridge_1_m17"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
