<?xml version="1.0"?>
<!-- acrg-bench asset Door_1; written by acrg-bench build-assets -->
<robot name="Door_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0095 1.0536" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="9.1950" ixy="0" ixz="0" iyy="11.2294" iyz="0" izz="2.0494"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 1.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_1_t0.obj" scale="1 1 1"/></geometry>
      <material name="Door_1_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 1.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8500 0.0400 2.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4600 -0.0075 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1000"/></geometry>
      <material name="Door_1_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4600 -0.0075 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4600 -0.0075 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1000"/></geometry>
      <material name="Door_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4600 -0.0075 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.0450 2.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 2.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8500 0.0450 0.0700"/></geometry>
      <material name="Door_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 2.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8500 0.0450 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0110 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6900 0.0020 0.0120"/></geometry>
      <material name="Door_1_m4"><color rgba="0.5040 0.3780 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0110 0.8000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6900 0.0020 0.0120"/></geometry>
      <material name="Door_1_m5"><color rgba="0.5040 0.3780 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0110 1.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6900 0.0020 0.0120"/></geometry>
      <material name="Door_1_m6"><color rgba="0.5040 0.3780 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0110 1.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6900 0.0020 0.0120"/></geometry>
      <material name="Door_1_m7"><color rgba="0.5040 0.3780 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3550 0.0140 1.0000" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="Door_1_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3550 0.0240 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0120 0.0240"/></geometry>
      <material name="Door_1_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.0260 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0080 0.0200"/></geometry>
      <material name="Door_1_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3550 0.0120 0.9300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Door_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Door_1_m11"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
