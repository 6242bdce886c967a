<?xml version="1.0"?>
<!-- acrg-bench asset Ottoman_1; written by acrg-bench build-assets -->
<robot name="Ottoman_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2000" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.2086" ixy="0" ixz="0" iyy="0.2086" iyz="0" izz="0.2540"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_pouf.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m0"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_pouf.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib0.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m1"><color rgba="0.7360 0.5704 0.2576 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib1.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m2"><color rgba="0.6800 0.5270 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib2.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m3"><color rgba="0.7360 0.5704 0.2576 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib3.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m4"><color rgba="0.6800 0.5270 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib4.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m5"><color rgba="0.7360 0.5704 0.2576 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_rib5.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m6"><color rgba="0.6800 0.5270 0.2380 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_1_m7"><color rgba="0.6000 0.4650 0.2100 1.0000"/></material>
    </visual>
  </link>
</robot>
