<?xml version="1.0"?>
<!-- acrg-bench asset Vanity_0; written by acrg-bench build-assets -->
<robot name="Vanity_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0203 0.4213" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="2.5783" ixy="0" ixz="0" iyy="3.0112" iyz="0" izz="1.6672"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0200 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5800 0.4200 0.7100"/></geometry>
      <material name="Vanity_0_m0"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0200 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5800 0.4200 0.7100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vanity_0_t1.obj" scale="1 1 1"/></geometry>
      <material name="Vanity_0_m1"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.4600 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0350 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.3500 0.0800"/></geometry>
      <material name="Vanity_0_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0350 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.3500 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1990 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5720 0.0180 0.7020"/></geometry>
      <material name="Vanity_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2450 0.2245 0.6900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Vanity_0_m4"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2450 0.2135 0.6050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_0_m5"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2450 0.2135 0.7750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_0_m6"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
  </link>
</robot>
