<?xml version="1.0"?>
<!-- acrg-bench asset WallShelf_1; written by acrg-bench build-assets -->
<robot name="WallShelf_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0016 0.1709" rpy="0 0 0"/>
      <mass value="3.4800"/>
      <inertia ixx="0.0215" ixy="0" ixz="0" iyy="0.1143" iyz="0" izz="0.1160"/>
    </inertial>
    <visual>
      <origin xyz="-0.2000 -0.0970 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.1600"/></geometry>
      <material name="WallShelf_1_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2000 -0.0970 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2000 -0.0100 0.1570" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.1800 0.0060"/></geometry>
      <material name="WallShelf_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2000 -0.0100 0.1570" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.1800 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2000 -0.0270 0.0800" rpy="0.7484 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.1910 0.0060"/></geometry>
      <material name="WallShelf_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 -0.0970 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.1600"/></geometry>
      <material name="WallShelf_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2000 -0.0970 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2000 -0.0100 0.1570" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.1800 0.0060"/></geometry>
      <material name="WallShelf_1_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2000 -0.0100 0.1570" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.1800 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2000 -0.0270 0.0800" rpy="0.7484 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.1910 0.0060"/></geometry>
      <material name="WallShelf_1_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2000 0.0250"/></geometry>
      <material name="WallShelf_1_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.2000 0.0250"/></geometry>
    </collision>
  </link>
</robot>
