<?xml version="1.0"?>
<!-- acrg-bench asset GarbageCan_3; written by acrg-bench build-assets -->
<robot name="GarbageCan_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0225 0.2985" rpy="0 0 0"/>
      <mass value="2.0000"/>
      <inertia ixx="0.0815" ixy="0" ixz="0" iyy="0.0684" iyz="0" izz="0.0339"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0225 0.2650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.3300 0.5300"/></geometry>
      <material name="GarbageCan_3_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0225 0.2650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.3300 0.5300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0225 0.5450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.2700 0.0300"/></geometry>
      <material name="GarbageCan_3_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0225 0.5450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.2700 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1575 0.5300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_3_v2.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_3_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1575 0.5300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0300" length="0.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1125 0.5300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_3_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1125 0.5300" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0300" length="0.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0225 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.3200 0.0300"/></geometry>
      <material name="GarbageCan_3_m4"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0225 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.3200 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1625 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1250 0.0500 0.0180"/></geometry>
      <material name="GarbageCan_3_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1445 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.0040 0.0200"/></geometry>
      <material name="GarbageCan_3_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
