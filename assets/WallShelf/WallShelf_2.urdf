<?xml version="1.0"?>
<!-- acrg-bench asset WallShelf_2; written by acrg-bench build-assets -->
<robot name="WallShelf_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0042 0.0188" rpy="0 0 0"/>
      <mass value="4.0000"/>
      <inertia ixx="0.0230" ixy="0" ixz="0" iyy="0.3355" iyz="0" izz="0.3542"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.2500 0.0300"/></geometry>
      <material name="WallShelf_2_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.2500 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1190 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0120 0.0250"/></geometry>
      <material name="WallShelf_2_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1190 0.0425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0120 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1190 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0120 0.0500"/></geometry>
      <material name="WallShelf_2_m2"><color rgba="0.3400 0.2210 0.1360 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1190 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0120 0.0500"/></geometry>
    </collision>
  </link>
</robot>
