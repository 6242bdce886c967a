<?xml version="1.0"?>
<!-- acrg-bench asset Kettle_2; written by acrg-bench build-assets -->
<robot name="Kettle_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0336 0.0738" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0113" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0103"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_plate_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_plate.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0336 0.1680" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m3"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0464 0.0425" rpy="0.0000 1.2120 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0789 0.0750" rpy="0.0000 0.4636 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0964 0.1300" rpy="0.0000 0.1651 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1089 0.1725" rpy="0.0000 0.5404 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1339 0.1900" rpy="0.0000 1.2925 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m8"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0664 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m9"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0914 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1014 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m11"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1164 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_2_m12"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1186 0.1375" rpy="0.0000 0.0997 -1.5708"/>
      <geometry><box size="0.0502 0.0200 0.0200"/></geometry>
      <material name="Kettle_2_m13"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1386 0.0950" rpy="0.0000 1.4601 1.5708"/>
      <geometry><box size="0.0906 0.0200 0.0200"/></geometry>
      <material name="Kettle_2_m14"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1186 0.0450" rpy="0.0000 0.3218 1.5708"/>
      <geometry><box size="0.0316 0.0200 0.0200"/></geometry>
      <material name="Kettle_2_m15"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
