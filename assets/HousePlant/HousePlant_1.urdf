<?xml version="1.0"?>
<!-- acrg-bench asset HousePlant_1; written by acrg-bench build-assets -->
<robot name="HousePlant_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.5306" ixy="0" ixz="0" iyy="0.5432" iyz="0" izz="0.0982"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_1_pot.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_1_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2775" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_1_m1"><color rgba="0.2500 0.1800 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0971 0.0190 0.5607" rpy="0.0000 0.2069 0.1931"/>
      <geometry><box size="0.0600 0.0120 0.5737"/></geometry>
      <material name="HousePlant_1_m2"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0512 0.0474 0.5910" rpy="0.0000 0.0956 0.7467"/>
      <geometry><box size="0.0600 0.0120 0.6248"/></geometry>
      <material name="HousePlant_1_m3"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0262 0.0795 0.6075" rpy="0.0000 0.1328 1.2530"/>
      <geometry><box size="0.0600 0.0120 0.6608"/></geometry>
      <material name="HousePlant_1_m4"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0334 0.0695 0.5959" rpy="0.0000 0.1169 2.0190"/>
      <geometry><box size="0.0600 0.0120 0.6361"/></geometry>
      <material name="HousePlant_1_m5"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0752 0.0260 0.5785" rpy="0.0000 0.1318 2.8082"/>
      <geometry><box size="0.0600 0.0120 0.6022"/></geometry>
      <material name="HousePlant_1_m6"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0772 -0.0410 0.5727" rpy="0.0000 0.1605 3.6294"/>
      <geometry><box size="0.0600 0.0120 0.5929"/></geometry>
      <material name="HousePlant_1_m7"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0488 -0.0734 0.5385" rpy="0.0000 0.1842 4.1251"/>
      <geometry><box size="0.0600 0.0120 0.5259"/></geometry>
      <material name="HousePlant_1_m8"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0031 -0.0634 0.5857" rpy="0.0000 0.0766 4.7619"/>
      <geometry><box size="0.0600 0.0120 0.6132"/></geometry>
      <material name="HousePlant_1_m9"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0504 -0.0456 0.6327" rpy="0.0000 0.0790 5.5477"/>
      <geometry><box size="0.0600 0.0120 0.7076"/></geometry>
      <material name="HousePlant_1_m10"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
  </link>
</robot>
