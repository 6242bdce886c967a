<?xml version="1.0"?>
<!-- acrg-bench asset Rug_3; written by acrg-bench build-assets -->
<robot name="Rug_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0 0 0"/>
      <mass value="4.2000"/>
      <inertia ixx="0.3500" ixy="0" ixz="0" iyy="0.6860" iyz="0" izz="1.0360"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 1.0000 0.0050"/></geometry>
      <material name="Rug_3_m0"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 1.0000 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.4350 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3200 0.0500 0.0010"/></geometry>
      <material name="Rug_3_m1"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.4350 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3200 0.0500 0.0010"/></geometry>
      <material name="Rug_3_m2"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6350 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.8200 0.0010"/></geometry>
      <material name="Rug_3_m3"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6350 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.8200 0.0010"/></geometry>
      <material name="Rug_3_m4"><color rgba="0.8900 0.8400 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0600 0.0010"/></geometry>
      <material name="Rug_3_m5"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0600 0.0010"/></geometry>
      <material name="Rug_3_m6"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2000 0.0055" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0600 0.0010"/></geometry>
      <material name="Rug_3_m7"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
  </link>
</robot>
