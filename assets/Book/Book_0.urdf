<?xml version="1.0"?>
<!-- acrg-bench asset Book_0; written by acrg-bench build-assets -->
<robot name="Book_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0017 0.0000 0.0160" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0024" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.2400 0.0030"/></geometry>
      <material name="Book_0_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.2400 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0005 0.0000 0.0305" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.2400 0.0030"/></geometry>
      <material name="Book_0_m1"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0305" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.2400 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0765 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2400 0.0320"/></geometry>
      <material name="Book_0_m2"><color rgba="0.5440 0.1700 0.1530 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0765 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2400 0.0320"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0015 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2320 0.0260"/></geometry>
      <material name="Book_0_m3"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0015 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.2320 0.0260"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0800 -0.0840 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0256"/></geometry>
      <material name="Book_0_m4"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0800 0.0840 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0256"/></geometry>
      <material name="Book_0_m5"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 0.0480 0.0325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0880 0.0432 0.0010"/></geometry>
      <material name="Book_0_m6"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
  </link>
</robot>
