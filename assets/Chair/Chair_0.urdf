<?xml version="1.0"?>
<!-- acrg-bench asset Chair_0; written by acrg-bench build-assets -->
<robot name="Chair_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0421 0.4530" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.4110" ixy="0" ixz="0" iyy="0.4182" iyz="0" izz="0.1542"/>
    </inertial>
    <visual>
      <origin xyz="-0.2020 0.1920 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.4200"/></geometry>
      <material name="Chair_0_m0"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2020 0.1920 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.4200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2020 -0.1920 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.9000"/></geometry>
      <material name="Chair_0_m1"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2020 -0.1920 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.9000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2020 0.1920 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.4200"/></geometry>
      <material name="Chair_0_m2"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2020 0.1920 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.4200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2020 -0.1920 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.9000"/></geometry>
      <material name="Chair_0_m3"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2020 -0.1920 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0360 0.0360 0.9000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.4200 0.0300"/></geometry>
      <material name="Chair_0_m4"><color rgba="0.6175 0.4730 0.3370 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.4200 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1920 0.3900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3680 0.0200 0.0500"/></geometry>
      <material name="Chair_0_m5"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2020 0.0000 0.3900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3480 0.0500"/></geometry>
      <material name="Chair_0_m6"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2020 0.0000 0.3900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3480 0.0500"/></geometry>
      <material name="Chair_0_m7"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1920 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3680 0.0200 0.0200"/></geometry>
      <material name="Chair_0_m8"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2020 0.0000 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3480 0.0200"/></geometry>
      <material name="Chair_0_m9"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2020 0.0000 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3480 0.0200"/></geometry>
      <material name="Chair_0_m10"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1920 0.8550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0300 0.0700"/></geometry>
      <material name="Chair_0_m11"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1920 0.8550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0300 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1920 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3680 0.0250 0.0300"/></geometry>
      <material name="Chair_0_m12"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1200 -0.1920 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0150 0.2500"/></geometry>
      <material name="Chair_0_m13"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 -0.1920 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0150 0.2500"/></geometry>
      <material name="Chair_0_m14"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 -0.1920 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0150 0.2500"/></geometry>
      <material name="Chair_0_m15"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1200 -0.1920 0.6700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0150 0.2500"/></geometry>
      <material name="Chair_0_m16"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
