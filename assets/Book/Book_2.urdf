<?xml version="1.0"?>
<!-- acrg-bench asset Book_2; written by acrg-bench build-assets -->
<robot name="Book_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0018 0.0000 0.0100" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0022" ixy="0" ixz="0" iyy="0.0010" iyz="0" izz="0.0032"/>
    </inertial>
    <visual>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2300 0.0030"/></geometry>
      <material name="Book_2_m0"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2300 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0005 0.0000 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2300 0.0030"/></geometry>
      <material name="Book_2_m1"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2300 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0715 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2300 0.0200"/></geometry>
      <material name="Book_2_m2"><color rgba="0.3060 0.4250 0.3060 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0715 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2300 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0015 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.2220 0.0140"/></geometry>
      <material name="Book_2_m3"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0015 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.2220 0.0140"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0750 -0.0805 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0160"/></geometry>
      <material name="Book_2_m4"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0750 0.0805 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0160"/></geometry>
      <material name="Book_2_m5"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 0.0460 0.0205" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0825 0.0414 0.0010"/></geometry>
      <material name="Book_2_m6"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
  </link>
</robot>
