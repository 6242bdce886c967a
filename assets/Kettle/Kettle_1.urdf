<?xml version="1.0"?>
<!-- acrg-bench asset Kettle_1; written by acrg-bench build-assets -->
<robot name="Kettle_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0365 0.0775" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0107" ixy="0" ixz="0" iyy="0.0079" iyz="0" izz="0.0095"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m0"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0365 0.1650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0685 0.0950" rpy="0.0000 0.7854 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1185 0.1450" rpy="-0.7800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Kettle_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0815 0.1800" rpy="0.0000 0.1244 -1.5708"/>
      <geometry><mesh filename="meshes/Kettle_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0085 0.1800" rpy="0.0000 0.1244 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0365 0.2200" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Kettle_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="Kettle_1_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
