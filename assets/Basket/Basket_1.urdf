<?xml version="1.0"?>
<!-- acrg-bench asset Basket_1; written by acrg-bench build-assets -->
<robot name="Basket_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1300" rpy="0 0 0"/>
      <mass value="1.2000"/>
      <inertia ixx="0.0148" ixy="0" ixz="0" iyy="0.0220" iyz="0" izz="0.0232"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_1_body.obj" scale="1 1 1"/></geometry>
      <material name="Basket_1_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Basket_1_cuff.obj" scale="1 1 1"/></geometry>
      <material name="Basket_1_m1"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1930 0.0000 0.1750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0900 0.0280"/></geometry>
      <material name="Basket_1_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1930 0.0000 0.1750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0900 0.0280"/></geometry>
      <material name="Basket_1_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
