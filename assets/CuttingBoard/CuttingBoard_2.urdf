<?xml version="1.0"?>
<!-- acrg-bench asset CuttingBoard_2; written by acrg-bench build-assets -->
<robot name="CuttingBoard_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0052 0.0000 0.0138" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0051" ixy="0" ixz="0" iyy="0.0098" iyz="0" izz="0.0148"/>
    </inertial>
    <visual>
      <origin xyz="-0.1500 -0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_2_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1500 -0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0100" length="0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1500 0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_2_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1500 0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0100" length="0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1500 -0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_2_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1500 -0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0100" length="0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1500 0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_2_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1500 0.1000 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0100" length="0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.2600 0.0120"/></geometry>
      <material name="CuttingBoard_2_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.2600 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0150 0.0000 0.0210" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.3000 0.2000 0.0100"/></geometry>
      <material name="CuttingBoard_2_m5"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0150 0.0000 0.0210" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.3000 0.2000 0.0100"/></geometry>
    </collision>
  </link>
</robot>
