<?xml version="1.0"?>
<!-- acrg-bench asset CuttingBoard_1; written by acrg-bench build-assets -->
<robot name="CuttingBoard_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.0150 0.0000 0.0140" rpy="0 0 0"/>
      <mass value="1.3000"/>
      <inertia ixx="0.0112" ixy="0" ixz="0" iyy="0.0134" iyz="0" izz="0.0244"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_1_board.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_1_m0"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_1_board.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_1_groove.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_1_m1"><color rgba="0.4125 0.2850 0.1650 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1550 0.0000 0.0140" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/CuttingBoard_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="CuttingBoard_1_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
