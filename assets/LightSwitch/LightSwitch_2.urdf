<?xml version="1.0"?>
<!-- acrg-bench asset LightSwitch_2; written by acrg-bench build-assets -->
<robot name="LightSwitch_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0040 0.0600" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
      <material name="LightSwitch_2_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0006 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0740 0.0010 0.1140"/></geometry>
      <material name="LightSwitch_2_m1"><color rgba="0.7480 0.7570 0.7750 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0010 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0020 0.0400"/></geometry>
      <material name="LightSwitch_2_m2"><color rgba="0.3600 0.3760 0.4000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0033 0.0630" rpy="0.0000 0.6435 1.5708"/>
      <geometry><mesh filename="meshes/LightSwitch_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_2_m3"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0012 0.0120" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_2_m4"><color rgba="0.5400 0.5475 0.5625 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0012 0.1080" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_2_m5"><color rgba="0.5400 0.5475 0.5625 1.0000"/></material>
    </visual>
  </link>
</robot>
