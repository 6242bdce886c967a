<?xml version="1.0"?>
<!-- acrg-bench asset Rug_1; written by acrg-bench build-assets -->
<robot name="Rug_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0 0 0"/>
      <mass value="4.8000"/>
      <inertia ixx="0.4000" ixy="0" ixz="0" iyy="1.0240" iyz="0" izz="1.4240"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 1.0000 0.0050"/></geometry>
      <material name="Rug_1_m0"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 1.0000 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6857 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m1"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4571 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2286 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m3"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m4"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2286 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m5"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4571 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m6"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6857 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.9200 0.0010"/></geometry>
      <material name="Rug_1_m7"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
  </link>
</robot>
