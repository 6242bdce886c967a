<?xml version="1.0"?>
<!-- acrg-bench asset WallCabinet_0; written by acrg-bench build-assets -->
<robot name="WallCabinet_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0200 0.3500" rpy="0 0 0"/>
      <mass value="21.0000"/>
      <inertia ixx="1.0389" ixy="0" ixz="0" iyy="1.4875" iyz="0" izz="0.8114"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0200 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2820 0.7000"/></geometry>
      <material name="WallCabinet_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0200 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2820 0.7000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1300 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5920 0.0180 0.6920"/></geometry>
      <material name="WallCabinet_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2600 0.1555 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.1200"/></geometry>
      <material name="WallCabinet_0_m2"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2600 0.1445 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_0_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2600 0.1445 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_0_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
