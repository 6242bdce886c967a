<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeTable_2; written by acrg-bench build-assets -->
<robot name="CoffeeTable_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2341" rpy="0 0 0"/>
      <mass value="20.0000"/>
      <inertia ixx="0.9375" ixy="0" ixz="0" iyy="2.7375" iyz="0" izz="3.0000"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.6000 0.0400"/></geometry>
      <material name="CoffeeTable_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.6000 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.2300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1200 0.5200 0.3600"/></geometry>
      <material name="CoffeeTable_2_m1"><color rgba="0.7820 0.7820 0.7650 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.2300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1200 0.5200 0.3600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0400 0.4400 0.0500"/></geometry>
      <material name="CoffeeTable_2_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0400 0.4400 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2700 0.2690 0.2550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_2_t3.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_2_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2700 0.2880 0.3200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 0.2690 0.2550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_2_t5.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_2_m5"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 0.2880 0.3200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
