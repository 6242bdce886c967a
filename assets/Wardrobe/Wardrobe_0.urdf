<?xml version="1.0"?>
<!-- acrg-bench asset Wardrobe_0; written by acrg-bench build-assets -->
<robot name="Wardrobe_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0102 1.0054" rpy="0 0 0"/>
      <mass value="90.0000"/>
      <inertia ixx="32.7000" ixy="0" ixz="0" iyy="37.9567" iyz="0" izz="10.6568"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 1.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5600 1.8800"/></geometry>
      <material name="Wardrobe_0_m0"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 1.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5600 1.8800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.5300 0.0800"/></geometry>
      <material name="Wardrobe_0_m1"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.5300 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0075 1.9800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0300 0.5950 0.0400"/></geometry>
      <material name="Wardrobe_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0075 1.9800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0300 0.5950 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2500 0.2790 1.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 1.8720"/></geometry>
      <material name="Wardrobe_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3045 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_0_m4"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2935 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_0_m5"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2935 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_0_m6"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.2790 1.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 1.8720"/></geometry>
      <material name="Wardrobe_0_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3045 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_0_m8"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2935 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_0_m9"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2935 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_0_m10"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
  </link>
</robot>
