<?xml version="1.0"?>
<!-- acrg-bench asset Basket_2; written by acrg-bench build-assets -->
<robot name="Basket_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2100" rpy="0 0 0"/>
      <mass value="2.5000"/>
      <inertia ixx="0.0883" ixy="0" ixz="0" iyy="0.0883" iyz="0" izz="0.0505"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_body.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m0"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave0.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m1"><color rgba="0.6840 0.6300 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave1.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m2"><color rgba="0.6232 0.5740 0.4920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave2.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m3"><color rgba="0.6840 0.6300 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave3.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m4"><color rgba="0.6232 0.5740 0.4920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave4.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m5"><color rgba="0.6840 0.6300 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave5.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m6"><color rgba="0.6232 0.5740 0.4920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave6.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m7"><color rgba="0.6840 0.6300 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave7.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m8"><color rgba="0.6232 0.5740 0.4920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave8.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m9"><color rgba="0.6840 0.6300 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_weave9.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m10"><color rgba="0.6232 0.5740 0.4920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_rim.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m11"><color rgba="0.5320 0.4900 0.4200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_throw_v.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m12"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_2_fold_v.obj" scale="1 1 1"/></geometry>
      <material name="Basket_2_m13"><color rgba="0.7120 0.3600 0.3440 1.0000"/></material>
    </visual>
  </link>
</robot>
