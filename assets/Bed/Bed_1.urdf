<?xml version="1.0"?>
<!-- acrg-bench asset Bed_1; written by acrg-bench build-assets -->
<robot name="Bed_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0623 0.3608" rpy="0 0 0"/>
      <mass value="70.0000"/>
      <inertia ixx="32.2292" ixy="0" ixz="0" iyy="22.6479" iyz="0" izz="39.4479"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 1.9900 0.2200"/></geometry>
      <material name="Bed_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0300 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 1.9900 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.9950 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0600 1.1500"/></geometry>
      <material name="Bed_1_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.9950 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0600 1.1500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_1_t2.obj" scale="1 1 1"/></geometry>
      <material name="Bed_1_m2"><color rgba="0.7600 0.7505 0.7220 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0200 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 1.9700 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7600 -0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_1_m3"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7600 -0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7600 0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_1_m4"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7600 0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7600 -0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_1_m5"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7600 -0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7600 0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
      <material name="Bed_1_m6"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7600 0.9850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.9600 0.8550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4800 0.0100 0.4700"/></geometry>
      <material name="Bed_1_m7"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3900 -0.7450 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_1_t8.obj" scale="1 1 1"/></geometry>
      <material name="Bed_1_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3900 -0.7450 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.7000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3900 -0.7450 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_1_t9.obj" scale="1 1 1"/></geometry>
      <material name="Bed_1_m9"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3900 -0.7450 0.6100" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.7000 0.3600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2725 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bed_1_t10.obj" scale="1 1 1"/></geometry>
      <material name="Bed_1_m10"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2725 0.5600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5700 1.4950 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7775 0.2650 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4800 0.1800"/></geometry>
      <material name="Bed_1_m11"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7775 0.2650 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 1.4800 0.1800"/></geometry>
      <material name="Bed_1_m12"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3000 0.5840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5700 0.2500 0.0080"/></geometry>
      <material name="Bed_1_m13"><color rgba="0.8740 0.8050 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 1.0125 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 0.0150 0.1600"/></geometry>
      <material name="Bed_1_m14"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
  </link>
</robot>
