<?xml version="1.0"?>
<!-- acrg-bench asset DiningTable_3; written by acrg-bench build-assets -->
<robot name="DiningTable_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.6629" rpy="0 0 0"/>
      <mass value="44.0000"/>
      <inertia ixx="4.7117" ixy="0" ixz="0" iyy="9.2492" iyz="0" izz="9.8358"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.8500 0.0350"/></geometry>
      <material name="DiningTable_3_m0"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.8500 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6300 -0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_3_v1.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_3_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6300 -0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0325" length="0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6300 0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_3_v2.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_3_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6300 0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0325" length="0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6300 -0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_3_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6300 -0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0325" length="0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6300 0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_3_v4.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_3_m4"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6300 0.3550 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0325" length="0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3500 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2600 0.0550 0.0800"/></geometry>
      <material name="DiningTable_3_m5"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3500 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2600 0.0550 0.0800"/></geometry>
      <material name="DiningTable_3_m6"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6250 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.7100 0.0800"/></geometry>
      <material name="DiningTable_3_m7"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6250 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.7100 0.0800"/></geometry>
      <material name="DiningTable_3_m8"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
  </link>
</robot>
