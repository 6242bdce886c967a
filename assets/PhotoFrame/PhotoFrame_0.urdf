<?xml version="1.0"?>
<!-- acrg-bench asset PhotoFrame_0; written by acrg-bench build-assets -->
<robot name="PhotoFrame_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0370 0.0964" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0410 0.0986" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0150 0.2000"/></geometry>
      <material name="PhotoFrame_0_m0"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0410 0.0986" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0150 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0487 0.1006" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.1140 0.0010 0.1640"/></geometry>
      <material name="PhotoFrame_0_m1"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0492 0.1008" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0940 0.0010 0.1440"/></geometry>
      <material name="PhotoFrame_0_m2"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0605 0.0591" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0940 0.0012 0.0576"/></geometry>
      <material name="PhotoFrame_0_m3"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0113 0.0515 0.0939" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0207 0.0014 0.0547"/></geometry>
      <material name="PhotoFrame_0_m4"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0113 0.0422 0.1287" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0014 0.0150"/></geometry>
      <material name="PhotoFrame_0_m5"><color rgba="0.6240 0.4240 0.4240 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0230 0.0648" rpy="0.0000 0.9338 -1.5708"/>
      <geometry><box size="0.1513 0.0300 0.0060"/></geometry>
      <material name="PhotoFrame_0_m6"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0230 0.0648" rpy="0.0000 0.9338 -1.5708"/>
      <geometry><box size="0.1513 0.0300 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0680 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0120 0.0040"/></geometry>
      <material name="PhotoFrame_0_m7"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0680 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0120 0.0040"/></geometry>
    </collision>
  </link>
</robot>
