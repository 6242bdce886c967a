<?xml version="1.0"?>
<!-- acrg-bench asset Magazine_1; written by acrg-bench build-assets -->
<robot name="Magazine_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0008 0.0000 0.0040" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0023" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0.0008 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2300 0.3000 0.0070"/></geometry>
      <material name="Magazine_1_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0008 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2300 0.3000 0.0070"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0008 0.0000 0.0079" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2310 0.3010 0.0008"/></geometry>
      <material name="Magazine_1_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0008 -0.0240 0.0086" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1840 0.1650 0.0006"/></geometry>
      <material name="Magazine_1_m2"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0008 0.1080 0.0086" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1840 0.0360 0.0006"/></geometry>
      <material name="Magazine_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1143 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.3010 0.0080"/></geometry>
      <material name="Magazine_1_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
