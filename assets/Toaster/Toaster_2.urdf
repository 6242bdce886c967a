<?xml version="1.0"?>
<!-- acrg-bench asset Toaster_2; written by acrg-bench build-assets -->
<robot name="Toaster_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0113 -0.0042 0.0948" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0178" iyz="0" izz="0.0171"/>
    </inertial>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3080 0.1580 0.0150"/></geometry>
      <material name="Toaster_2_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3080 0.1580 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1500 0.1400"/></geometry>
      <material name="Toaster_2_m1"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1500 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.1675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1000 0.0250"/></geometry>
      <material name="Toaster_2_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.1675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1000 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0542 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_2_m3"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0542 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0250" length="0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 0.0457 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_2_m4"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 0.0457 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0250" length="0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0342 0.1805" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1860 0.0220 0.0020"/></geometry>
      <material name="Toaster_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 -0.0342 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1980 0.0300 0.0010"/></geometry>
      <material name="Toaster_2_m6"><color rgba="0.5120 0.1600 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 0.0258 0.1805" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1860 0.0220 0.0020"/></geometry>
      <material name="Toaster_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 0.0258 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1980 0.0300 0.0010"/></geometry>
      <material name="Toaster_2_m8"><color rgba="0.5120 0.1600 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1407 -0.0042 0.0990" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0120 0.0990"/></geometry>
      <material name="Toaster_2_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1527 -0.0042 0.1116" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0300 0.0140"/></geometry>
      <material name="Toaster_2_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1013 0.0758 0.0630" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_2_m11"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1013 0.0817 0.0690" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0030 0.0100"/></geometry>
      <material name="Toaster_2_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
