<?xml version="1.0"?>
<!-- acrg-bench asset Ottoman_2; written by acrg-bench build-assets -->
<robot name="Ottoman_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2616" rpy="0 0 0"/>
      <mass value="14.0000"/>
      <inertia ixx="0.4843" ixy="0" ixz="0" iyy="1.2014" iyz="0" izz="1.2066"/>
    </inertial>
    <visual>
      <origin xyz="-0.3900 -0.1650 0.0522" rpy="-0.0800 0.0800 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3900 -0.1650 0.0522" rpy="-0.0800 0.0800 0.0000"/>
      <geometry><cylinder radius="0.0160" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3900 0.1650 0.0522" rpy="0.0800 0.0800 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3900 0.1650 0.0522" rpy="0.0800 0.0800 0.0000"/>
      <geometry><cylinder radius="0.0160" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3900 -0.1650 0.0522" rpy="-0.0800 -0.0800 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3900 -0.1650 0.0522" rpy="-0.0800 -0.0800 0.0000"/>
      <geometry><cylinder radius="0.0160" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3900 0.1650 0.0522" rpy="0.0800 -0.0800 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3900 0.1650 0.0522" rpy="0.0800 -0.0800 0.0000"/>
      <geometry><cylinder radius="0.0160" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2372" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.4500 0.2700"/></geometry>
      <material name="Ottoman_2_m4"><color rgba="0.2610 0.3420 0.4770 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2372" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.4500 0.2700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_top.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m5"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_top.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3000 -0.0900 0.4475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m6"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3000 0.0900 0.4475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m7"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1000 -0.0900 0.4486" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m8"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1000 0.0900 0.4486" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m9"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1000 -0.0900 0.4486" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m10"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1000 0.0900 0.4486" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m11"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3000 -0.0900 0.4475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m12"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3000 0.0900 0.4475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Ottoman_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Ottoman_2_m13"><color rgba="0.2030 0.2660 0.3710 1.0000"/></material>
    </visual>
  </link>
</robot>
