<?xml version="1.0"?>
<!-- acrg-bench asset Box_1; written by acrg-bench build-assets -->
<robot name="Box_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2250" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.1710" ixy="0" ixz="0" iyy="0.2351" iyz="0" izz="0.2359"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.4500 0.4500"/></geometry>
      <material name="Box_1_m0"><color rgba="0.7100 0.5600 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.4500 0.4500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.4520 0.0020"/></geometry>
      <material name="Box_1_m1"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2260 0.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_1_m2"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2260 0.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0020 0.0800"/></geometry>
      <material name="Box_1_m3"><color rgba="0.8000 0.7000 0.5200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2980 0.0000 0.4495" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4520 0.0030"/></geometry>
      <material name="Box_1_m4"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2980 0.0000 0.4495" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.4520 0.0030"/></geometry>
      <material name="Box_1_m5"><color rgba="0.4970 0.3920 0.2660 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.2260 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0020 0.0700"/></geometry>
      <material name="Box_1_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
