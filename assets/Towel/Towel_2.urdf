<?xml version="1.0"?>
<!-- acrg-bench asset Towel_2; written by acrg-bench build-assets -->
<robot name="Towel_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0015 0.0598" rpy="0 0 0"/>
      <mass value="0.7000"/>
      <inertia ixx="0.0041" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0042"/>
    </inertial>
    <visual>
      <origin xyz="-0.0380 -0.0015 0.0380" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m0"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0380 -0.0015 0.0380" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0380" length="0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_spiral0_v.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m1"><color rgba="0.5850 0.3975 0.3975 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0015 0.0380" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m2"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0380 -0.0015 0.0380" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0380" length="0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_spiral1_v.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m3"><color rgba="0.5850 0.3975 0.3975 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0015 0.1034" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m4"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0015 0.1034" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0380" length="0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_2_spiral2_v.obj" scale="1 1 1"/></geometry>
      <material name="Towel_2_m5"><color rgba="0.6975 0.6075 0.2100 1.0000"/></material>
    </visual>
  </link>
</robot>
