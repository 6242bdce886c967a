<?xml version="1.0"?>
<!-- acrg-bench asset Nightstand_1; written by acrg-bench build-assets -->
<robot name="Nightstand_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0085 0.2506" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.3869" ixy="0" ixz="0" iyy="0.4100" iyz="0" izz="0.2969"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3500 0.0250"/></geometry>
      <material name="Nightstand_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3500 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.2375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3320 0.4750"/></geometry>
      <material name="Nightstand_1_m1"><color rgba="0.7544 0.7544 0.7380 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.2375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3320 0.4750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1660 0.3650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3720 0.0180 0.2020"/></geometry>
      <material name="Nightstand_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1850 0.3650" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_1_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1660 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3720 0.0180 0.2020"/></geometry>
      <material name="Nightstand_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1850 0.1550" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1620 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.0100 0.0500"/></geometry>
      <material name="Nightstand_1_m6"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
  </link>
</robot>
