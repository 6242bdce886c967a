<?xml version="1.0"?>
<!-- acrg-bench asset Armchair_0; written by acrg-bench build-assets -->
<robot name="Armchair_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0865 0.3790" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="2.8385" ixy="0" ixz="0" iyy="2.8385" iyz="0" izz="2.6667"/>
    </inertial>
    <visual>
      <origin xyz="-0.3300 -0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
      <material name="Armchair_0_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3300 -0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3300 0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
      <material name="Armchair_0_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3300 0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3300 -0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
      <material name="Armchair_0_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3300 -0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3300 0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
      <material name="Armchair_0_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3300 0.3300 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.2050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t4.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m4"><color rgba="0.5100 0.2210 0.1955 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.2050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.7800 0.2100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3200 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t5.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m5"><color rgba="0.5100 0.2210 0.1955 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3200 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.1600 0.7500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3300 0.0000 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m6"><color rgba="0.5100 0.2210 0.1955 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3300 0.0000 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.8000 0.5300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3300 0.0000 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t7.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m7"><color rgba="0.5100 0.2210 0.1955 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3300 0.0000 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.8000 0.5300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t8.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m8"><color rgba="0.6480 0.2808 0.2484 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5120 0.6400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1550 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_0_t9.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_0_m9"><color rgba="0.6480 0.2808 0.2484 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1550 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5120 0.1700 0.3500"/></geometry>
    </collision>
  </link>
</robot>
