<?xml version="1.0"?>
<!-- acrg-bench asset WallCabinet_2; written by acrg-bench build-assets -->
<robot name="WallCabinet_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0200 0.3250" rpy="0 0 0"/>
      <mass value="24.0000"/>
      <inertia ixx="1.0789" ixy="0" ixz="0" iyy="2.4650" iyz="0" izz="1.8539"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0200 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3020 0.6500"/></geometry>
      <material name="WallCabinet_2_m0"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0200 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3020 0.6500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2250 0.1400 0.0315" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4420 0.0180 0.0550"/></geometry>
      <material name="WallCabinet_2_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2250 0.1400 0.6185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4420 0.0180 0.0550"/></geometry>
      <material name="WallCabinet_2_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4185 0.1400 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.0180 0.5320"/></geometry>
      <material name="WallCabinet_2_m3"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0315 0.1400 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.0180 0.5320"/></geometry>
      <material name="WallCabinet_2_m4"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2250 0.1390 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3320 0.0040 0.5320"/></geometry>
      <material name="WallCabinet_2_m5"><color rgba="0.7400 0.8500 0.8800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2250 0.1360 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3320 0.0020 0.0160"/></geometry>
      <material name="WallCabinet_2_m6"><color rgba="0.5920 0.6800 0.7040 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 0.1655 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.1200"/></geometry>
      <material name="WallCabinet_2_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 0.1545 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 0.1545 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_2_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2250 0.1400 0.0315" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4420 0.0180 0.0550"/></geometry>
      <material name="WallCabinet_2_m10"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2250 0.1400 0.6185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4420 0.0180 0.0550"/></geometry>
      <material name="WallCabinet_2_m11"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0315 0.1400 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.0180 0.5320"/></geometry>
      <material name="WallCabinet_2_m12"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4185 0.1400 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.0180 0.5320"/></geometry>
      <material name="WallCabinet_2_m13"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2250 0.1390 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3320 0.0040 0.5320"/></geometry>
      <material name="WallCabinet_2_m14"><color rgba="0.7400 0.8500 0.8800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2250 0.1360 0.3250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3320 0.0020 0.0160"/></geometry>
      <material name="WallCabinet_2_m15"><color rgba="0.5920 0.6800 0.7040 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 0.1655 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.1200"/></geometry>
      <material name="WallCabinet_2_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 0.1545 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_2_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 0.1545 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="WallCabinet_2_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
