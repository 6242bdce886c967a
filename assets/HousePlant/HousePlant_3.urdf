<?xml version="1.0"?>
<!-- acrg-bench asset HousePlant_3; written by acrg-bench build-assets -->
<robot name="HousePlant_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1300" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.3200" ixy="0" ixz="0" iyy="0.2981" iyz="0" izz="0.1682"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_3_pot.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_3_m0"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_3_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_3_v1.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_3_m1"><color rgba="0.2500 0.1800 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0650 0.0000 0.4502" rpy="0.0000 0.3000 0.0000"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m2"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0815 0.0470 0.3935" rpy="0.0000 0.5500 0.5236"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m3"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0325 0.0563 0.4502" rpy="0.0000 0.3000 1.0472"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m4"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0941 0.3935" rpy="0.0000 0.5500 1.5708"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m5"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0325 0.0563 0.4502" rpy="0.0000 0.3000 2.0944"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m6"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0815 0.0470 0.3935" rpy="0.0000 0.5500 2.6180"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m7"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0650 0.0000 0.4502" rpy="0.0000 0.3000 3.1416"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m8"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0815 -0.0470 0.3935" rpy="0.0000 0.5500 3.6652"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m9"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0325 -0.0563 0.4502" rpy="0.0000 0.3000 4.1888"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m10"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0941 0.3935" rpy="0.0000 0.5500 4.7124"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m11"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0325 -0.0563 0.4502" rpy="0.0000 0.3000 5.2360"/>
      <geometry><box size="0.0700 0.0100 0.4400"/></geometry>
      <material name="HousePlant_3_m12"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0815 -0.0470 0.3935" rpy="0.0000 0.5500 5.7596"/>
      <geometry><box size="0.0700 0.0100 0.3600"/></geometry>
      <material name="HousePlant_3_m13"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
  </link>
</robot>
