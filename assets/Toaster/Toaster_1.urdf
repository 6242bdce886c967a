<?xml version="1.0"?>
<!-- acrg-bench asset Toaster_1; written by acrg-bench build-assets -->
<robot name="Toaster_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0112 0.1077" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0101" ixy="0" ixz="0" iyy="0.0141" iyz="0" izz="0.0140"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0112 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2680 0.1780 0.0150"/></geometry>
      <material name="Toaster_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0112 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2680 0.1780 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0112 0.0775" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.1700 0.1250"/></geometry>
      <material name="Toaster_1_m1"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0112 0.0775" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.1700 0.1250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0112 0.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0500 0.0600"/></geometry>
      <material name="Toaster_1_m2"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0112 0.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0500 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0363 0.1400" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_1_m3"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0363 0.1400" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0600" length="0.2600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0138 0.1400" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_1_m4"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0138 0.1400" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0600" length="0.2600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0452 0.2005" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1612 0.0220 0.0020"/></geometry>
      <material name="Toaster_1_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0452 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1716 0.0300 0.0010"/></geometry>
      <material name="Toaster_1_m6"><color rgba="0.7200 0.6720 0.5440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0228 0.2005" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1612 0.0220 0.0020"/></geometry>
      <material name="Toaster_1_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0228 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1716 0.0300 0.0010"/></geometry>
      <material name="Toaster_1_m8"><color rgba="0.7200 0.6720 0.5440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0780 0.0758 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0040 0.1100"/></geometry>
      <material name="Toaster_1_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0780 0.0878 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0250 0.0140"/></geometry>
      <material name="Toaster_1_m10"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0780 0.0788 0.0700" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_1_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0780 0.0848 0.0760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0030 0.0100"/></geometry>
      <material name="Toaster_1_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
