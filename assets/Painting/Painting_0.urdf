<?xml version="1.0"?>
<!-- acrg-bench asset Painting_0; written by acrg-bench build-assets -->
<robot name="Painting_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0042 0.2250" rpy="0 0 0"/>
      <mass value="2.8100"/>
      <inertia ixx="0.0476" ixy="0" ixz="0" iyy="0.1317" iyz="0" izz="0.0845"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0400"/></geometry>
      <material name="Painting_0_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0400"/></geometry>
      <material name="Painting_0_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2800 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0300 0.3700"/></geometry>
      <material name="Painting_0_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2800 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0300 0.3700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2800 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0300 0.3700"/></geometry>
      <material name="Painting_0_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2800 0.0000 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0300 0.3700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.0150 0.3700"/></geometry>
      <material name="Painting_0_m4"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 0.2250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.0150 0.3700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0005 0.1148" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4800 0.0010 0.1095"/></geometry>
      <material name="Painting_0_m5"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1372 0.0015 0.2289" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="Painting_0_m6"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0124 0.0025 0.2083" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1081 0.0010 0.0779"/></geometry>
      <material name="Painting_0_m7"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1391 0.0035 0.1646" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_0_v8.obj" scale="1 1 1"/></geometry>
      <material name="Painting_0_m8"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0155 0.0045 0.2804" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1334 0.0010 0.0984"/></geometry>
      <material name="Painting_0_m9"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
  </link>
</robot>
