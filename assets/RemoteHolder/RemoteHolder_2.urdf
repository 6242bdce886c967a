<?xml version="1.0"?>
<!-- acrg-bench asset RemoteHolder_2; written by acrg-bench build-assets -->
<robot name="RemoteHolder_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0073 0.0414" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0011"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0310 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0600 0.0080"/></geometry>
      <material name="RemoteHolder_2_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0310 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0600 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0570 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.1200"/></geometry>
      <material name="RemoteHolder_2_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0570 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0050 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.1200"/></geometry>
      <material name="RemoteHolder_2_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0050 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0810 -0.0310 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.1200"/></geometry>
      <material name="RemoteHolder_2_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0810 -0.0310 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0810 -0.0310 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.1200"/></geometry>
      <material name="RemoteHolder_2_m4"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0810 -0.0310 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0290 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0600 0.0080"/></geometry>
      <material name="RemoteHolder_2_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0290 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0600 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0030 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.0700"/></geometry>
      <material name="RemoteHolder_2_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0030 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0550 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.0700"/></geometry>
      <material name="RemoteHolder_2_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0550 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0080 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0810 0.0290 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.0700"/></geometry>
      <material name="RemoteHolder_2_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0810 0.0290 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0810 0.0290 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.0700"/></geometry>
      <material name="RemoteHolder_2_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0810 0.0290 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0440 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0020 0.0180"/></geometry>
      <material name="RemoteHolder_2_m10"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
  </link>
</robot>
