<?xml version="1.0"?>
<!-- acrg-bench asset LightSwitch_1; written by acrg-bench build-assets -->
<robot name="LightSwitch_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
      <material name="LightSwitch_1_m0"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0035 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0080 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0010 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0740 0.0010 0.1140"/></geometry>
      <material name="LightSwitch_1_m1"><color rgba="0.9100 0.8560 0.7120 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0140 0.0030 0.0600" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0050 0.0520"/></geometry>
      <material name="LightSwitch_1_m2"><color rgba="0.8550 0.7980 0.6460 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0140 0.0030 0.0600" rpy="-0.0800 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0050 0.0520"/></geometry>
      <material name="LightSwitch_1_m3"><color rgba="0.8550 0.7980 0.6460 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0017 0.0120" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_1_m4"><color rgba="0.6750 0.6300 0.5100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0017 0.1080" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LightSwitch_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="LightSwitch_1_m5"><color rgba="0.6750 0.6300 0.5100 1.0000"/></material>
    </visual>
  </link>
</robot>
