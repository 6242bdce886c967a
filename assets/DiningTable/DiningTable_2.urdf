<?xml version="1.0"?>
<!-- acrg-bench asset DiningTable_2; written by acrg-bench build-assets -->
<robot name="DiningTable_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.5580" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="4.5573" ixy="0" ixz="0" iyy="4.5573" iyz="0" izz="5.8333"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_2_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.5000" length="0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.6900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_2_m1"><color rgba="0.3400 0.2210 0.1360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_2_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.3625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0600" length="0.6050"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_2_m3"><color rgba="0.3200 0.2080 0.1280 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.2600" length="0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_2_m4"><color rgba="0.3200 0.2080 0.1280 1.0000"/></material>
    </visual>
  </link>
</robot>
