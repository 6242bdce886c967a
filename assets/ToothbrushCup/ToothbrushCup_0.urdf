<?xml version="1.0"?>
<!-- acrg-bench asset ToothbrushCup_0; written by acrg-bench build-assets -->
<robot name="ToothbrushCup_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0030 0.0000 0.0500" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_0_cup_v.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_0_cup.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0204 0.0073 0.1051" rpy="0.0000 -1.3708 0.4000"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_0_m1"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0339 0.0191 0.1786" rpy="0.0000 0.2000 0.4000"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 -0.0033 0.1047" rpy="0.0000 -1.3508 -2.9832"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_0_m3"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0349 -0.0117 0.1779" rpy="0.0000 0.2200 3.3000"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_0_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
