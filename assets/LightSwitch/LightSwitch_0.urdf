<?xml version="1.0"?>
<!-- acrg-bench asset LightSwitch_0; written by acrg-bench build-assets -->
<robot name="LightSwitch_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
      <material name="LightSwitch_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0010 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0740 0.0010 0.1140"/></geometry>
      <material name="LightSwitch_0_m1"><color rgba="0.9280 0.9280 0.9100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0030 0.0600" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0050 0.0520"/></geometry>
      <material name="LightSwitch_0_m2"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0017 0.0120" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_0_m3"><color rgba="0.6900 0.6900 0.6750 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0017 0.1080" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_0_m4"><color rgba="0.6900 0.6900 0.6750 1.0000"/></material>
    </visual>
  </link>
</robot>
