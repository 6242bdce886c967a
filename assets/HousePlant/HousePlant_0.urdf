<?xml version="1.0"?>
<!-- acrg-bench asset HousePlant_0; written by acrg-bench build-assets -->
<robot name="HousePlant_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1500" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.2521" ixy="0" ixz="0" iyy="0.2480" iyz="0" izz="0.1031"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_pot.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m0"><color rgba="0.7000 0.4000 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2775" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m1"><color rgba="0.2500 0.1800 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0089 0.0818 0.4605" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m2"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0168 0.0018 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m3"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0728 0.0098 0.4747" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m4"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0232 -0.0852 0.4794" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m5"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0207 -0.0309 0.5315" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m6"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0565 0.0347 0.4157" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m7"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0004 -0.0016 0.5351" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v8.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m8"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0727 0.0197 0.4122" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m9"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0009 -0.0218 0.5027" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m10"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0146 0.0255 0.4749" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m11"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0138 0.0177 0.4696" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_0_v12.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_0_m12"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
  </link>
</robot>
