<?xml version="1.0"?>
<!-- acrg-bench asset Desk_2; written by acrg-bench build-assets -->
<robot name="Desk_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.6616" rpy="0 0 0"/>
      <mass value="30.0000"/>
      <inertia ixx="2.1625" ixy="0" ixz="0" iyy="4.4313" iyz="0" izz="3.7813"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Desk_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Desk_2_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.5500 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5000 -0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
      <material name="Desk_2_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5000 -0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5000 0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
      <material name="Desk_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5000 0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0200"/></geometry>
      <material name="Desk_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5000 0.0000 0.7100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0300"/></geometry>
      <material name="Desk_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5000 -0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
      <material name="Desk_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5000 -0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5000 0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
      <material name="Desk_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5000 0.2200 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0200"/></geometry>
      <material name="Desk_2_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5000 0.0000 0.7100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.4700 0.0300"/></geometry>
      <material name="Desk_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2200 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0300 0.0600"/></geometry>
      <material name="Desk_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
