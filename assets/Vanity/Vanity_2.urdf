<?xml version="1.0"?>
<!-- acrg-bench asset Vanity_2; written by acrg-bench build-assets -->
<robot name="Vanity_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0186 0.4952" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="2.5958" ixy="0" ixz="0" iyy="4.7833" iyz="0" izz="3.6458"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0200 0.4850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vanity_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Vanity_2_m0"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0200 0.4850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9800 0.4600 0.5700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vanity_2_t1.obj" scale="1 1 1"/></geometry>
      <material name="Vanity_2_m1"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4600 -0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
      <material name="Vanity_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4600 -0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4600 0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
      <material name="Vanity_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4600 0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4600 -0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
      <material name="Vanity_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4600 -0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4600 0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
      <material name="Vanity_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4600 0.1900 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9200 0.3600 0.0200"/></geometry>
      <material name="Vanity_2_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9200 0.3600 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2450 0.2190 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vanity_2_t7.obj" scale="1 1 1"/></geometry>
      <material name="Vanity_2_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2450 0.2445 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2205 0.0110 0.0110"/></geometry>
      <material name="Vanity_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3402 0.2335 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1497 0.2335 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_2_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2450 0.2190 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vanity_2_t11.obj" scale="1 1 1"/></geometry>
      <material name="Vanity_2_m11"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2450 0.2445 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2205 0.0110 0.0110"/></geometry>
      <material name="Vanity_2_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1497 0.2335 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_2_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3402 0.2335 0.6600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_2_m14"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
