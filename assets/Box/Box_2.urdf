<?xml version="1.0"?>
<!-- acrg-bench asset Box_2; written by acrg-bench build-assets -->
<robot name="Box_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3122" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.6062" ixy="0" ixz="0" iyy="0.6865" iyz="0" izz="0.4238"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.4500 0.4000"/></geometry>
      <material name="Box_2_m0"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.4500 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.4520 0.0020"/></geometry>
      <material name="Box_2_m1"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2260 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_2_m2"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2260 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_2_m3"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2730 0.0000 0.3995" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4520 0.0030"/></geometry>
      <material name="Box_2_m4"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2730 0.0000 0.3995" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4520 0.0030"/></geometry>
      <material name="Box_2_m5"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1750 0.2260 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0020 0.0700"/></geometry>
      <material name="Box_2_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.5600" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.4000 0.3500 0.3200"/></geometry>
      <material name="Box_2_m7"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5600" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.4000 0.3500 0.3200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.7210" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.0500 0.3520 0.0020"/></geometry>
      <material name="Box_2_m8"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0435 0.1705 0.6800" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_2_m9"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0435 -0.1705 0.6800" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_2_m10"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1918 0.0490 0.7195" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.0040 0.3520 0.0030"/></geometry>
      <material name="Box_2_m11"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1918 -0.0490 0.7195" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.0040 0.3520 0.0030"/></geometry>
      <material name="Box_2_m12"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0533 0.1953 0.6300" rpy="0.0000 0.0000 0.2500"/>
      <geometry><box size="0.1200 0.0020 0.0700"/></geometry>
      <material name="Box_2_m13"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
