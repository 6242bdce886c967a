<?xml version="1.0"?>
<!-- acrg-bench asset CellPhone_2; written by acrg-bench build-assets -->
<robot name="CellPhone_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0 0 0"/>
      <mass value="0.2000"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0720 0.1520 0.0080"/></geometry>
      <material name="CellPhone_2_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0004 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0720 0.1520 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0360 0.0300 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0008 0.0220 0.0030"/></geometry>
      <material name="CellPhone_2_m1"><color rgba="0.3150 0.3290 0.3500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0194 0.0570 0.0086" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0260 0.0280 0.0012"/></geometry>
      <material name="CellPhone_2_m2"><color rgba="0.2700 0.2820 0.3000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0244 0.0630 0.0095" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0244 0.0630 0.0098" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m4"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0244 0.0510 0.0095" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0244 0.0510 0.0098" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m6"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0134 0.0570 0.0095" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0134 0.0570 0.0098" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m8"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0082" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_2_m9"><color rgba="0.6150 0.6290 0.6500 1.0000"/></material>
    </visual>
  </link>
</robot>
