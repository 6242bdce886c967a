<?xml version="1.0"?>
<!-- acrg-bench asset RemoteHolder_0; written by acrg-bench build-assets -->
<robot name="RemoteHolder_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0005 0.0311" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.0026"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0005 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1100 0.0100"/></geometry>
      <material name="RemoteHolder_0_m0"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0005 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1100 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0505 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.0100 0.0850"/></geometry>
      <material name="RemoteHolder_0_m1"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0505 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.0100 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0495 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.0100 0.0850"/></geometry>
      <material name="RemoteHolder_0_m2"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0495 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.0100 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1150 -0.0005 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0900 0.0850"/></geometry>
      <material name="RemoteHolder_0_m3"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1150 -0.0005 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0900 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1150 -0.0005 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0900 0.0850"/></geometry>
      <material name="RemoteHolder_0_m4"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1150 -0.0005 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0900 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0400 -0.0005 0.0361" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0900 0.0723"/></geometry>
      <material name="RemoteHolder_0_m5"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0400 -0.0005 0.0361" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0900 0.0723"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0400 -0.0005 0.0361" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0900 0.0723"/></geometry>
      <material name="RemoteHolder_0_m6"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0400 -0.0005 0.0361" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0900 0.0723"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.0010 0.0200"/></geometry>
      <material name="RemoteHolder_0_m7"><color rgba="0.4400 0.3040 0.1760 1.0000"/></material>
    </visual>
  </link>
</robot>
