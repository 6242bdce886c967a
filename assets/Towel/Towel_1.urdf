<?xml version="1.0"?>
<!-- acrg-bench asset Towel_1; written by acrg-bench build-assets -->
<robot name="Towel_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0030 0.0000 0.0446" rpy="0 0 0"/>
      <mass value="0.8000"/>
      <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.0084" iyz="0" izz="0.0115"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_1_bath.obj" scale="1 1 1"/></geometry>
      <material name="Towel_1_m0"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_1_bath.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_1_hand_v.obj" scale="1 1 1"/></geometry>
      <material name="Towel_1_m1"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_1_hand.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1000 0.0000 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.1700 0.0020"/></geometry>
      <material name="Towel_1_m2"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
  </link>
</robot>
