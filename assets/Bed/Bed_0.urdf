<?xml version="1.0"?>
<!-- acrg-bench asset Bed_0; written by acrg-bench build-assets -->
<robot name="Bed_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0534 0.3544" rpy="0 0 0"/>
      <mass value="70.0000"/>
      <inertia ixx="29.1667" ixy="0" ixz="0" iyy="17.2667" iyz="0" izz="34.7667"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 1.9400 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.9700 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t1.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.9700 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0600 1.0000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t2.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m2"><color rgba="0.7600 0.7505 0.7220 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 1.9200 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6600 -0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_0_m3"><color rgba="0.2800 0.1820 0.1120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6600 -0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6600 0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_0_m4"><color rgba="0.2800 0.1820 0.1120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6600 0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6600 -0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_0_m5"><color rgba="0.2800 0.1820 0.1120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6600 -0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6600 0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_0_m6"><color rgba="0.2800 0.1820 0.1120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6600 0.9600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3400 -0.7200 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t7.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3400 -0.7200 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3400 -0.7200 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t8.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3400 -0.7200 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2725 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_0_t9.obj" scale="1 1 1"/></geometry>
      <material name="Bed_0_m9"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2725 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3700 1.4450 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6775 0.2650 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4300 0.1800"/></geometry>
      <material name="Bed_0_m10"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6775 0.2650 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4300 0.1800"/></geometry>
      <material name="Bed_0_m11"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2750 0.5840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3700 0.2500 0.0080"/></geometry>
      <material name="Bed_0_m12"><color rgba="0.3335 0.4370 0.6095 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.9875 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 0.0150 0.1600"/></geometry>
      <material name="Bed_0_m13"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
  </link>
</robot>
