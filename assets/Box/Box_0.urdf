<?xml version="1.0"?>
<!-- acrg-bench asset Box_0; written by acrg-bench build-assets -->
<robot name="Box_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.1226" ixy="0" ixz="0" iyy="0.1588" iyz="0" izz="0.1722"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.4000 0.3600"/></geometry>
      <material name="Box_0_m0"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.4000 0.3600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.3610" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.4020 0.0020"/></geometry>
      <material name="Box_0_m1"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2010 0.3200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_0_m2"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2010 0.3200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_0_m3"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2480 0.0000 0.3595" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4020 0.0030"/></geometry>
      <material name="Box_0_m4"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2480 0.0000 0.3595" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4020 0.0030"/></geometry>
      <material name="Box_0_m5"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1500 0.2010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0020 0.0700"/></geometry>
      <material name="Box_0_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
