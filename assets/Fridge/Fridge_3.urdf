<?xml version="1.0"?>
<!-- acrg-bench asset Fridge_3; written by acrg-bench build-assets -->
<robot name="Fridge_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0259 0.8647" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="17.1469" ixy="0" ixz="0" iyy="16.5767" iyz="0" izz="4.4142"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0480 0.8150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.6100 1.6300"/></geometry>
      <material name="Fridge_3_m0"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0480 0.8150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.6100 1.6300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0480 1.6650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.4700 0.0700"/></geometry>
      <material name="Fridge_3_m1"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0480 1.6650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.4700 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2830 1.6300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_3_v2.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_3_m2"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2830 1.6300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0700" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1870 1.6300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_3_m3"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1870 1.6300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0700" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2530 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5600 0.0100 0.0700"/></geometry>
      <material name="Fridge_3_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2300 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1380 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0460 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0460 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1380 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2300 0.2600 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_3_m10"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2820 1.4050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6160 0.0500 0.4440"/></geometry>
      <material name="Fridge_3_m11"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2820 1.4050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6160 0.0500 0.4440"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2820 0.6350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6160 0.0500 1.0840"/></geometry>
      <material name="Fridge_3_m12"><color rgba="0.5840 0.6750 0.5840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2820 0.6350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6160 0.0500 1.0840"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2820 1.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6200 0.0520 0.0060"/></geometry>
      <material name="Fridge_3_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3420 1.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.2600"/></geometry>
      <material name="Fridge_3_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3220 1.2400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_3_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3220 1.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_3_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3420 0.9050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.4500"/></geometry>
      <material name="Fridge_3_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3220 0.7000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_3_m18"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3220 1.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_3_m19"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3090 1.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0040 0.0250"/></geometry>
      <material name="Fridge_3_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3430 1.7060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5800 0.0040 0.0120"/></geometry>
      <material name="Fridge_3_m21"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
