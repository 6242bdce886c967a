<?xml version="1.0"?>
<!-- acrg-bench asset SideTable_1; written by acrg-bench build-assets -->
<robot name="SideTable_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3999" rpy="0 0 0"/>
      <mass value="8.0000"/>
      <inertia ixx="0.3811" ixy="0" ixz="0" iyy="0.3811" iyz="0" izz="0.2821"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/SideTable_1_t0.obj" scale="1 1 1"/></geometry>
      <material name="SideTable_1_m0"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.2300" length="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/SideTable_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="SideTable_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.5550"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/SideTable_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="SideTable_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1700" length="0.0200"/></geometry>
    </collision>
  </link>
</robot>
