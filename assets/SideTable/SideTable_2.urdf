<?xml version="1.0"?>
<!-- acrg-bench asset SideTable_2; written by acrg-bench build-assets -->
<robot name="SideTable_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2500" rpy="0 0 0"/>
      <mass value="8.0000"/>
      <inertia ixx="0.3065" ixy="0" ixz="0" iyy="0.2843" iyz="0" izz="0.2574"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.2375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.4200 0.4750"/></geometry>
      <material name="SideTable_2_m0"><color rgba="0.7820 0.7820 0.7650 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.4200 0.4750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.4200 0.0250"/></geometry>
      <material name="SideTable_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.4200 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2110 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.0020 0.2200"/></geometry>
      <material name="SideTable_2_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2190 0.3850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3720 0.0180 0.1620"/></geometry>
      <material name="SideTable_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2380 0.3850" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/SideTable_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="SideTable_2_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
