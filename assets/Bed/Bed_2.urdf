<?xml version="1.0"?>
<!-- acrg-bench asset Bed_2; written by acrg-bench build-assets -->
<robot name="Bed_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0366 0.3571" rpy="0 0 0"/>
      <mass value="70.0000"/>
      <inertia ixx="32.7833" ixy="0" ixz="0" iyy="25.9583" iyz="0" izz="44.6250"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 2.0400 0.2200"/></geometry>
      <material name="Bed_2_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 2.0400 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -1.0200 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.0600 1.1000"/></geometry>
      <material name="Bed_2_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -1.0200 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.0600 1.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_2_t2.obj" scale="1 1 1"/></geometry>
      <material name="Bed_2_m2"><color rgba="0.7600 0.7505 0.7220 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7400 2.0200 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8600 -1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_2_m3"><color rgba="0.3850 0.3920 0.3990 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8600 -1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8600 1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_2_m4"><color rgba="0.3850 0.3920 0.3990 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8600 1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8600 -1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_2_m5"><color rgba="0.3850 0.3920 0.3990 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8600 -1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8600 1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_2_m6"><color rgba="0.3850 0.3920 0.3990 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8600 1.0100 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 1.0300 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.0400 0.6200"/></geometry>
      <material name="Bed_2_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 1.0300 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.0400 0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4400 -0.7700 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_2_t8.obj" scale="1 1 1"/></geometry>
      <material name="Bed_2_m8"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4400 -0.7700 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4400 -0.7700 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_2_t9.obj" scale="1 1 1"/></geometry>
      <material name="Bed_2_m9"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4400 -0.7700 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2525 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_2_t10.obj" scale="1 1 1"/></geometry>
      <material name="Bed_2_m10"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2525 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7700 1.5050 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8775 0.2450 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4900 0.1800"/></geometry>
      <material name="Bed_2_m11"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.8775 0.2450 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4900 0.1800"/></geometry>
      <material name="Bed_2_m12"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3250 0.5840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7700 0.2500 0.0080"/></geometry>
      <material name="Bed_2_m13"><color rgba="0.4370 0.5520 0.4370 1.0000"/></material>
    </visual>
  </link>
</robot>
