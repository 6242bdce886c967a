<?xml version="1.0"?>
<!-- acrg-bench asset Kettle_0; written by acrg-bench build-assets -->
<robot name="Kettle_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0088 0.1045" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0094" ixy="0" ixz="0" iyy="0.0073" iyz="0" izz="0.0081"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_0_plate_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_0_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_0_plate.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_0_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_0_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0888 0.2025" rpy="0.0000 -0.3948 1.5708"/>
      <geometry><box size="0.0650 0.0400 0.0250"/></geometry>
      <material name="Kettle_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0692 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0300 0.0300"/></geometry>
      <material name="Kettle_0_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0862 0.1950" rpy="0.0000 0.1974 -1.5708"/>
      <geometry><box size="0.0510 0.0260 0.0250"/></geometry>
      <material name="Kettle_0_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1087 0.1275" rpy="0.0000 1.5338 1.5708"/>
      <geometry><box size="0.1351 0.0260 0.0250"/></geometry>
      <material name="Kettle_0_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0862 0.0575" rpy="0.0000 0.3588 1.5708"/>
      <geometry><box size="0.0427 0.0260 0.0200"/></geometry>
      <material name="Kettle_0_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0600 0.0608 0.1100" rpy="0.0000 0.0000 0.7000"/>
      <geometry><box size="0.0120 0.0060 0.0900"/></geometry>
      <material name="Kettle_0_m8"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
  </link>
</robot>
