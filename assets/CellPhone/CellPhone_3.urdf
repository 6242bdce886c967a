<?xml version="1.0"?>
<!-- acrg-bench asset CellPhone_3; written by acrg-bench build-assets -->
<robot name="CellPhone_3">
  <link name="base">
    <inertial>
      <origin xyz="-0.0004 0.0000 0.0043" rpy="0 0 0"/>
      <mass value="0.2000"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0043" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0780 0.1620 0.0085"/></geometry>
      <material name="CellPhone_3_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0004 0.0000 0.0043" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0780 0.1620 0.0085"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0390 0.0300 0.0043" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0008 0.0220 0.0030"/></geometry>
      <material name="CellPhone_3_m1"><color rgba="0.1820 0.2520 0.3850 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0000 0.0088" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0720 0.1560 0.0006"/></geometry>
      <material name="CellPhone_3_m2"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 0.0730 0.0093" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CellPhone_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="CellPhone_3_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
