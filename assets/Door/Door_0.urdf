<?xml version="1.0"?>
<!-- acrg-bench asset Door_0; written by acrg-bench build-assets -->
<robot name="Door_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0095 1.0385" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="8.9344" ixy="0" ixz="0" iyy="10.7677" iyz="0" izz="1.8483"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0400 2.0000"/></geometry>
      <material name="Door_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0400 2.0000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4350 -0.0075 1.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.0700"/></geometry>
      <material name="Door_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4350 -0.0075 1.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4350 -0.0075 1.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.0700"/></geometry>
      <material name="Door_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4350 -0.0075 1.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 2.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0450 0.0700"/></geometry>
      <material name="Door_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 2.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0450 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1700 0.0120 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0040 0.7000"/></geometry>
      <material name="Door_0_m4"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1700 0.0120 1.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0040 0.7000"/></geometry>
      <material name="Door_0_m5"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1700 0.0120 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0040 0.7000"/></geometry>
      <material name="Door_0_m6"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1700 0.0120 1.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2600 0.0040 0.7000"/></geometry>
      <material name="Door_0_m7"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3300 0.0140 1.0000" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_0_v8.obj" scale="1 1 1"/></geometry>
      <material name="Door_0_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3300 0.0240 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0120 0.0240"/></geometry>
      <material name="Door_0_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 0.0260 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0080 0.0200"/></geometry>
      <material name="Door_0_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3300 0.0120 0.9300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Door_0_m11"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
