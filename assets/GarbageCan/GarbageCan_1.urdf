<?xml version="1.0"?>
<!-- acrg-bench asset GarbageCan_1; written by acrg-bench build-assets -->
<robot name="GarbageCan_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0026 0.2782" rpy="0 0 0"/>
      <mass value="2.0000"/>
      <inertia ixx="0.0719" ixy="0" ixz="0" iyy="0.0719" iyz="0" izz="0.0316"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.3000 0.5000"/></geometry>
      <material name="GarbageCan_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.3000 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.5150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3080 0.3080 0.0300"/></geometry>
      <material name="GarbageCan_1_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3080 0.3080 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0600 0.5550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.1650 0.0500"/></geometry>
      <material name="GarbageCan_1_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0600 0.5550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.1650 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0265 0.5550" rpy="0.1500 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.0060 0.0400"/></geometry>
      <material name="GarbageCan_1_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3020 0.3020 0.0120"/></geometry>
      <material name="GarbageCan_1_m4"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.4400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3020 0.3020 0.0120"/></geometry>
      <material name="GarbageCan_1_m5"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
  </link>
</robot>
