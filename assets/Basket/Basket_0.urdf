<?xml version="1.0"?>
<!-- acrg-bench asset Basket_0; written by acrg-bench build-assets -->
<robot name="Basket_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0325" ixy="0" ixz="0" iyy="0.0327" iyz="0" izz="0.0414"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_body.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m0"><color rgba="0.7200 0.5800 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave0.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m1"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave1.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m2"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave2.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m3"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave3.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m4"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave4.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m5"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave5.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m6"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave6.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m7"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_weave7.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m8"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_rim.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m9"><color rgba="0.5400 0.4350 0.2850 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_handle0_v.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m10"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_0_handle2_v.obj" scale="1 1 1"/></geometry>
      <material name="Basket_0_m11"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
  </link>
</robot>
