<?xml version="1.0"?>
<!-- acrg-bench asset LaundryBasket_1; written by acrg-bench build-assets -->
<robot name="LaundryBasket_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3049" rpy="0 0 0"/>
      <mass value="3.0000"/>
      <inertia ixx="0.1469" ixy="0" ixz="0" iyy="0.1469" iyz="0" izz="0.0986"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_body.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m0"><color rgba="0.7200 0.5800 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave0.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m1"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave1.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m2"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave2.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m3"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave3.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m4"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave4.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m5"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave5.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m6"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave6.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m7"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave7.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m8"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave8.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m9"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave9.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m10"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave10.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m11"><color rgba="0.6480 0.5220 0.3420 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_weave11.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m12"><color rgba="0.5904 0.4756 0.3116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_lid.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m13"><color rgba="0.6120 0.4930 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_1_knob_v.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_1_m14"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
