<?xml version="1.0"?>
<!-- acrg-bench asset Pillow_2; written by acrg-bench build-assets -->
<robot name="Pillow_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0 0 0"/>
      <mass value="0.6000"/>
      <inertia ixx="0.0138" ixy="0" ixz="0" iyy="0.0138" iyz="0" izz="0.0250"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_pillow.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m0"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_pillow.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m1"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1100 -0.1100 0.1445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m2"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1100 -0.1100 0.1445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m3"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1100 0.1100 0.1445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m4"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1100 0.1100 0.1445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_2_m5"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
  </link>
</robot>
