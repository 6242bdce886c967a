<?xml version="1.0"?>
<!-- acrg-bench asset CellPhone_1; written by acrg-bench build-assets -->
<robot name="CellPhone_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.0004 0.0000 0.0045" rpy="0 0 0"/>
      <mass value="0.2000"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0670 0.1380 0.0090"/></geometry>
      <material name="CellPhone_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0004 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0670 0.1380 0.0090"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0335 0.0300 0.0045" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0008 0.0220 0.0030"/></geometry>
      <material name="CellPhone_1_m1"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0093" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.1020 0.0006"/></geometry>
      <material name="CellPhone_1_m2"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0116 0.0600 0.0098" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_1_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0600 0.0093" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.0015 0.0006"/></geometry>
      <material name="CellPhone_1_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 -0.0600 0.0094" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_1_m5"><color rgba="0.7820 0.7820 0.7650 1.0000"/></material>
    </visual>
  </link>
</robot>
